"""Example surfaces bundled with the workbench (built in code, no file needed)."""


def roof_surface():
    """The bundled example: a doubly curved B-spline roof, 40 m x 30 m, in millimetres.

    A bicubic B-spline surface with a dome in one half and a saddle in the other, so that
    the Gaussian curvature changes sign across it, as on real freeform roofs.
    """
    import Part
    from FreeCAD import Vector

    xs = [0.0, 8000.0, 16000.0, 24000.0, 32000.0, 40000.0]
    ys = [0.0, 7500.0, 15000.0, 22500.0, 30000.0]
    heights = [
        [0, 1500, 2500, 2500, 1500, 0],
        [1500, 4500, 6000, 3500, 2500, 2000],
        [2500, 6000, 8000, 3000, 3500, 3000],
        [1500, 4500, 6000, 3500, 2500, 2000],
        [0, 1500, 2500, 2500, 1500, 0],
    ]
    poles = [[Vector(x, y, heights[j][i]) for j, y in enumerate(ys)] for i, x in enumerate(xs)]
    surf = Part.BSplineSurface()
    surf.buildFromPolesMultsKnots(
        poles,
        [4, 1, 1, 4],
        [4, 1, 4],
        [0.0, 1.0 / 3, 2.0 / 3, 1.0],
        [0.0, 0.5, 1.0],
        False,
        False,
        3,
        3,
    )
    return surf


def roof_face():
    """The example roof as a Part face."""
    return roof_surface().toShape()
