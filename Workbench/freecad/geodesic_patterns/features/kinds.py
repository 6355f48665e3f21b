"""What a document object of the workbench is: its proxy's TYPE, the one place objects are
recognised. No feature or command guesses an object's kind from a property it happens to have
(a Part::Box has no SpacingCV, but a user's FeaturePython may)."""

GEODESIC = "GeodesicPatterns::Geodesic"
SHORTEST_GEODESIC = "GeodesicPatterns::ShortestGeodesic"
CURVATURE_ANALYSIS = "GeodesicPatterns::CurvatureAnalysis"
PATTERN = "GeodesicPatterns::GeodesicPattern"
WEB = "GeodesicPatterns::GeodesicWeb"
PANELS = "GeodesicPatterns::Panels"
FLAT_PANELS = "GeodesicPatterns::FlatPanels"
ADMISSIBILITY = "GeodesicPatterns::Admissibility"
NESTING = "GeodesicPatterns::Nesting"
GRIDSHELL_LATHS = "GeodesicPatterns::GridshellLaths"
SHOP_DRAWINGS = "GeodesicPatterns::ShopDrawings"
FLAT_PANEL_PIECE = "GeodesicPatterns::FlatPanelPiece"

# the names users read in messages
NAMES = {
    GEODESIC: "Geodesic",
    SHORTEST_GEODESIC: "ShortestGeodesic",
    CURVATURE_ANALYSIS: "CurvatureAnalysis",
    PATTERN: "GeodesicPattern",
    WEB: "GeodesicWeb",
    PANELS: "Panels",
    FLAT_PANELS: "FlatPanels",
    ADMISSIBILITY: "Admissibility",
    NESTING: "Nesting",
    GRIDSHELL_LATHS: "GridshellLaths",
    SHOP_DRAWINGS: "ShopDrawings",
    FLAT_PANEL_PIECE: "FlatPanelPiece",
}


def kind(obj):
    """The TYPE of obj's proxy (one of the names above), or None for anything else (None, an
    object of another workbench, a proxy whose module failed to load)."""
    return getattr(getattr(obj, "Proxy", None), "TYPE", None)


def is_a(obj, *kinds):
    """Whether obj is a workbench object of one of ``kinds``."""
    return obj is not None and kind(obj) in kinds


def described(obj):
    """How a message names what it got: 'nothing', or the label and what the object is."""
    if obj is None:
        return "nothing"
    k = kind(obj)
    what = NAMES.get(k) or getattr(obj, "TypeId", type(obj).__name__)
    return "%r, a %s" % (getattr(obj, "Label", "?"), what)


def require(obj, kinds, message):
    """obj when it is of one of ``kinds``; otherwise ValueError: ``message`` and what it got."""
    if isinstance(kinds, str):
        kinds = (kinds,)
    if not is_a(obj, *kinds):
        raise ValueError("%s (got %s)" % (message, described(obj)))
    return obj
