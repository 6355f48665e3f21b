"""Task panel of the ShortestGeodesic object: start and end on the face, typed or picked."""

from .. import QT_TRANSLATE_NOOP
from .base import EditPanel, PointRow, Row
from ..preferences import length


class ShortestTaskPanel(EditPanel):
    """Edits a ShortestGeodesic. With a Pick button down, the next click on the face places that
    end of the geodesic (``pick_end``: the End button is down when the panel opens)."""

    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Shortest geodesic")
    ICON = "ShortestGeodesic"
    ROWS = (
        PointRow("Start", QT_TRANSLATE_NOOP("GeodesicPatterns", "Start (u, v)")),
        PointRow("End", QT_TRANSLATE_NOOP("GeodesicPatterns", "End (u, v)")),
        Row("MaxEdgeLength", QT_TRANSLATE_NOOP("GeodesicPatterns", "Mesh edge length (0: automatic)")),
    )

    def __init__(self, obj, created, pick_end=False):
        super().__init__(obj, created)
        if pick_end:
            self.points[1].pick.setChecked(True)

    def result_text(self, o):
        return "Shortest geodesic %s on %d triangles (%d rerouting rounds)." % (
            length(o.GeodesicLength.Value, 3),
            o.MeshTriangles,
            o.Iterations,
        )
