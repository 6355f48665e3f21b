<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1">
<context>
    <name>App::Property</name>
    <message>
        <location filename="../../build/ts/property_docs.py" line="2"/>
        <source>Angle at which the families cross (0: 90 for two families, 60 for three)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="3"/>
        <source>Area of the flat panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="4"/>
        <source>Area of the pieces / area of the boards used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="5"/>
        <source>Binormal method, planks cut at the border: rows of planks beyond the pattern&apos;s outermost curves where the face reaches further than half a width past them (kept where they fit the surface as well as the rows inside)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="6"/>
        <source>Binormal method: the plank width (0: the pattern&apos;s width)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="7"/>
        <source>Boards used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="8"/>
        <source>Border-row planks left out: they would stand off the surface more than the rows inside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="9"/>
        <source>C = sqrt(2 sigma_max / E)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="10"/>
        <source>Curves of each family</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="11"/>
        <source>Cut the planks where they leave the face over its border</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="12"/>
        <source>Direction of the first family&apos;s source geodesic, from the face&apos;s u direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="13"/>
        <source>Direction of the source geodesic, from the face&apos;s u direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="14"/>
        <source>Each plank&apos;s ID, overall length and width and its end cuts&apos; set-backs (mm), as its dimensions read them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="15"/>
        <source>Each plank&apos;s joints: mm along the plank from its start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="16"/>
        <source>Every panel passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="17"/>
        <source>Evolution methods: most rows to each side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="18"/>
        <source>Fraction of the face&apos;s area inside the strips between curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="21"/>
        <source>How the curves are found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="22"/>
        <source>How the developable strips are built</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="23"/>
        <source>ISO 7200 landscape sheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="24"/>
        <source>Its ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="27"/>
        <source>Largest bow of a lath&apos;s development: the lateral bending it needs (0 along a geodesic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="28"/>
        <source>Largest chord error of the tessellation (0: no limit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="30"/>
        <source>Largest distance of a centreline from its chord, relative to its length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="33"/>
        <source>Largest non-planarity of a quad between rulings (relative; 0 for developable strips)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="34"/>
        <source>Largest offset from the surface, panel by panel (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="38"/>
        <source>Largest relative length change of an edge against the 3D panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="39"/>
        <source>Largest relative length change of an edge in the developments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="41"/>
        <source>Largest utilisation ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="42"/>
        <source>Lath IDs, family by family</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="43"/>
        <source>Least distance along a plank between its joints and its neighbours&apos; (0: joints where they fall)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="44"/>
        <source>Length actually traced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="45"/>
        <source>Length of a stock board or sheet (Board = custom)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="46"/>
        <source>Length of the longest lath</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="47"/>
        <source>Length of the shortest geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="48"/>
        <source>Length to trace; the geodesic stops earlier at the face&apos;s boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="49"/>
        <source>Level-set method: the energy F after the optimisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="50"/>
        <source>Level-set method: the initial field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="51"/>
        <source>Level-set methods: most Gauss-Newton iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="52"/>
        <source>Level-set methods: weight of the constant-width term F_w</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="53"/>
        <source>Level-set methods: weight of the regularity term F_Delta</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="54"/>
        <source>Longest piece a plank is cut into (0: the board length less two kerfs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="55"/>
        <source>Longest triangle edge of the tessellation (0: the face&apos;s diagonal / 50)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="56"/>
        <source>Material in the title blocks when no Admissibility is linked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="57"/>
        <source>Mean coefficient of variation of the spacing (standard deviation / mean)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="62"/>
        <source>Mesh edges and vertices crossed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="63"/>
        <source>Most Gauss-Newton iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="64"/>
        <source>Neighbouring panel pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="65"/>
        <source>Nodes of the web left out: a curve through them is a sliver at the border, too short for a lath</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="66"/>
        <source>Number of curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="67"/>
        <source>Number of families (2 or 3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="68"/>
        <source>Number of flat panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="69"/>
        <source>Number of laths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="70"/>
        <source>Number of nodes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="71"/>
        <source>Number of nodes (curve crossings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="72"/>
        <source>Number of panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="73"/>
        <source>Number of pieces (edges)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="74"/>
        <source>Optional: a Nesting object of the same planks (its pieces and boards go into the schedule)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="75"/>
        <source>Optional: a board catalogue of your own (JSON, the format of Resources/stock/boards.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="76"/>
        <source>Optional: a materials file of your own (JSON, the format of Resources/materials)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="77"/>
        <source>Optional: an Admissibility object of the same planks (material, thickness and utilisation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="78"/>
        <source>Optional: an edge drawn on the face; the source is the geodesic nearest to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="79"/>
        <source>Orient the source geodesic along the face&apos;s longest extent (ignores SourceAngle)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="80"/>
        <source>Overall length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="81"/>
        <source>Overall width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="83"/>
        <source>Panel IDs, face by face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="84"/>
        <source>Panel IDs, in layout order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="85"/>
        <source>Panels that fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="86"/>
        <source>Parallel transport method: angle of the curves to the source geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="87"/>
        <source>Part of the area where K &lt; 0 (asymptotic directions exist there)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="88"/>
        <source>Part of the surface the planks cover (their developments&apos; area less the overlaps, over the surface&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="89"/>
        <source>Per edge: deviation of its spacing from the width, as a fraction of it (the colours)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="90"/>
        <source>Per edge: the family it belongs to (0, 1, 2; the colours)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="91"/>
        <source>Per triangle: the Gaussian curvature K of the surface at its centre, in 1/m2 (the colours)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="92"/>
        <source>Per triangle: the colour of its curvature (blue -max |K|, white 0, red +max |K|), shown with Coloring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="93"/>
        <source>Piece labels, board by board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="94"/>
        <source>Pieces cut</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="95"/>
        <source>Pieces slide along their outlines and turn end for end (else they stand at their bounding boxes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="96"/>
        <source>Piecewise evolution: how far (in widths) a breakpoint moves to line up with the row before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="97"/>
        <source>Piecewise evolution: largest deviation from the width, as a fraction of it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="98"/>
        <source>Piecewise evolution: shortest piece aimed at (0: three widths)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="99"/>
        <source>Plank thickness (0: the material&apos;s first typical thickness)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="100"/>
        <source>Planks drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="101"/>
        <source>Planks of the border rows among them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="102"/>
        <source>Project name in the title blocks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="103"/>
        <source>Rerouting rounds the solver used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="104"/>
        <source>Rulings closer than this to the curve&apos;s tangent split the panel (binormal) or are dropped (tangent developable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="106"/>
        <source>Rulings left out where a panel was split (near-tangent rulings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="107"/>
        <source>Scale denominator of the planks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="108"/>
        <source>Scale denominator of the planks (0: the smallest standard scale at which the longest fits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="112"/>
        <source>Space between pieces and from the edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="113"/>
        <source>Space between the flat panels (0: a quarter of the widest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="114"/>
        <source>Spacing of the curves (the plank width)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="115"/>
        <source>Spacing of the curves of each family</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="116"/>
        <source>Start direction, from the face&apos;s u direction about its normal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="117"/>
        <source>Sum of the laths&apos; lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="118"/>
        <source>Sum of the panels&apos; lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="119"/>
        <source>The FlatPanels (or GridshellLaths) object drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="120"/>
        <source>The FlatPanels object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="121"/>
        <source>The FlatPanels object to nest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="122"/>
        <source>The GeodesicWeb object whose curves the laths follow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="123"/>
        <source>The Panels object to check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="124"/>
        <source>The Panels object to unroll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="125"/>
        <source>The board the planks are cut from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="126"/>
        <source>The energy after the optimisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="127"/>
        <source>The face to analyse (several faces of one shape: a shell; or a mesh)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="128"/>
        <source>The face to cover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="129"/>
        <source>The face to run on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="130"/>
        <source>The face to trace on (several faces of one shape: a shell; or a mesh)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="131"/>
        <source>The fewest boards the pieces&apos; area allows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="132"/>
        <source>The geodesic pattern the panels follow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="133"/>
        <source>The plank material</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="141"/>
        <source>The spreadsheet the table is written to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="143"/>
        <source>The stock board: auto (the catalogue&apos;s board with the best yield), custom (BoardLength x BoardWidth), or one of the catalogue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="144"/>
        <source>The thickness checked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="145"/>
        <source>The widest plank every panel allows (tensile limit d_max and the combined check)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="146"/>
        <source>The yield on BoardsLowerBound boards: no nesting can do better</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="147"/>
        <source>Tolerance of the B-spline faces fitted through the rulings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="148"/>
        <source>Total area of the gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="149"/>
        <source>Total area of the overlaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="150"/>
        <source>Trace backwards from the start too, and join the halves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="151"/>
        <source>Triangles of the tessellation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="152"/>
        <source>Weight of the constant-width term F_w</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="153"/>
        <source>Weight of the crossing-angle term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="154"/>
        <source>Weight of the regularity term F_Delta</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="155"/>
        <source>Where each panel&apos;s ID goes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="156"/>
        <source>Where the largest gap is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="157"/>
        <source>Where the rulings left out are (on the pattern curves)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="158"/>
        <source>Which plank (0: the first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="159"/>
        <source>Why the evolution stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="160"/>
        <source>Why the trace stopped: length, boundary or step_limit (backward/forward when both ways differ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="161"/>
        <source>Width of a lath</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="162"/>
        <source>Width of a stock board or sheet (Board = custom)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="19"/>
        <source>How far the planks&apos; end cuts are set back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="20"/>
        <source>How far the planks&apos; start cuts are set back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="25"/>
        <source>Its sheets: the planks&apos;, then the schedule&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="26"/>
        <source>Largest Gaussian curvature, 1/m2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="29"/>
        <source>Largest crossing angle at a node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="31"/>
        <source>Largest gap between neighbouring panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="32"/>
        <source>Largest gap, per pair (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="35"/>
        <source>Largest offset of a panel from the surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="36"/>
        <source>Largest overlap between neighbouring panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="37"/>
        <source>Largest overlap, per pair (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="40"/>
        <source>Largest spacing between neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="58"/>
        <source>Mean crossing angle at the nodes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="59"/>
        <source>Mean of |K| over the triangles, weighted by their area, 1/m2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="60"/>
        <source>Mean offset of the panels from the surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="61"/>
        <source>Mean spacing between neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="82"/>
        <source>Overlap area, per pair (mm^2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="109"/>
        <source>Smallest Gaussian curvature, 1/m2 (negative: a saddle)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="110"/>
        <source>Smallest crossing angle at a node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="111"/>
        <source>Smallest spacing between neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="134"/>
        <source>The planks&apos; IDs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="135"/>
        <source>The planks&apos; overall lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="136"/>
        <source>The planks&apos; overall widths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="137"/>
        <source>The planks&apos; shapes its views project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="138"/>
        <source>The planks&apos; views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="139"/>
        <source>The schedule&apos;s spreadsheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="140"/>
        <source>The schedule&apos;s view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="105"/>
        <source>Rulings cut away because they stood off the surface more than the standoff bound</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../build/ts/property_docs.py" line="142"/>
        <source>The standoff bound applied (MaxStandoff, or the automatic one)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="66"/>
        <source>close the open task panel first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="17"/>
        <source>Admissibility</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="64"/>
        <source>Panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="20"/>
        <source>Material</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="20"/>
        <source>Thickness (0: the material&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="26"/>
        <source>every panel passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="26"/>
        <source>panels fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="38"/>
        <source>Failing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="43"/>
        <source>Nest on boards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="71"/>
        <source>Flat planks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="47"/>
        <source>Board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="47"/>
        <source>Board length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="47"/>
        <source>Board width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="47"/>
        <source>Kerf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="47"/>
        <source>Stock length (0: the board&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="47"/>
        <source>Joint stagger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="47"/>
        <source>Nest on outlines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="69"/>
        <source>Shop drawings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="72"/>
        <source>Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="72"/>
        <source>Material (without an Admissibility)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="72"/>
        <source>Sheet size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="93"/>
        <source>Gridshell laths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="95"/>
        <source>Web</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="96"/>
        <source>Lath width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="118"/>
        <source>Export for the workshop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="124"/>
        <source>Object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="127"/>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="135"/>
        <source>Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="146"/>
        <source>Folder for the workshop&apos;s files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="156"/>
        <source>Writes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="158"/>
        <source>%d exist already: you will be asked before they are replaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="169"/>
        <source>Export for the workshop: choose a folder first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/geodesic.py" line="12"/>
        <source>Geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/geodesic.py" line="14"/>
        <source>Angle to u direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/geodesic.py" line="14"/>
        <source>Length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/geodesic.py" line="14"/>
        <source>Start point (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Mesh edge length (0: automatic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="248"/>
        <source>Pick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="251"/>
        <source>Click on the face in the 3D view to place this point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="589"/>
        <source>Not computed: see the report view for the reason.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="624"/>
        <source>click on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="12"/>
        <source>Pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="13"/>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="13"/>
        <source>Panel width (0: the pattern&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="13"/>
        <source>Smallest ruling angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="13"/>
        <source>Fitting tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="13"/>
        <source>Cut at the border</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="13"/>
        <source>Border rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="62"/>
        <source>Unroll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="65"/>
        <source>Spacing (0: a quarter of the widest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="14"/>
        <source>Geodesic pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="16"/>
        <source>Angle to the source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Source point (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Source direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="16"/>
        <source>Along the longest extent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="16"/>
        <source>Tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="16"/>
        <source>Breakpoint alignment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="16"/>
        <source>Level-set start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="16"/>
        <source>Regularity weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/pattern.py" line="16"/>
        <source>Width weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Mesh deflection (0: no limit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Plank material</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Plank thickness (0: the material&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Board catalogue (JSON; empty: the bundled)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Stock board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Drawing sheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/shortest.py" line="12"/>
        <source>Shortest geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/shortest.py" line="14"/>
        <source>Start (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/shortest.py" line="14"/>
        <source>End (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="9"/>
        <source>Geodesic web</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Families</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Crossing angle (0: automatic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/web.py" line="11"/>
        <source>Angle weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/view_providers.py" line="139"/>
        <source>Pattern: spacing off the width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/view_providers.py" line="180"/>
        <source>Planks: offset from the surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/geodesic.py" line="33"/>
        <source>Curvature analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/view_providers.py" line="282"/>
        <source>Gaussian curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="342"/>
        <source>Aim</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="345"/>
        <source>Click on the face in the 3D view: the direction points there</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Lengths in the panels&apos; results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/fabrication.py" line="72"/>
        <source>Scale 1: (0: the smallest that fits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Drawing scale 1: (0: the smallest that fits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/progress.py" line="30"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/progress.py" line="34"/>
        <source>Geodesic Patterns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="596"/>
        <source>Preview on a mesh %gx coarser; the full mesh follows when you pause.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="467"/>
        <source>Update dependent objects</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/base.py" line="469"/>
        <source>Recompute the objects that depend on this one at every edit too (otherwise at OK)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/task_panels/planks.py" line="13"/>
        <source>Largest standoff (0: automatic)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Admissibility</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="346"/>
        <source>Admissibility</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="353"/>
        <source>Checks every panel against a material (strain, width limit, bending, shear): select a Panels object, then choose the material and thickness; the thesis&apos; Tab. 2 goes to a spreadsheet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Curvature</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="255"/>
        <source>Curvature analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="256"/>
        <source>The Gaussian curvature of a face, shown on its tessellation from blue (saddles, K &lt; 0) through white to red (domes), with a colour bar in 1/m2: select a face, several faces or a mesh</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_ExampleRoof</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="93"/>
        <source>Example roof</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="88"/>
        <source>Adds the bundled example: a doubly curved B-spline roof, 40 m x 30 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Export</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="487"/>
        <source>Export for the workshop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="482"/>
        <source>Writes panels.dxf (CUT, MARK, TEXT; every board and piece named), schedule.csv and the shop drawings as PDF and SVG into a folder: select a Nesting object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Geodesic</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="118"/>
        <source>Geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="113"/>
        <source>Straightest geodesic on a face: select a face, several faces or a mesh (the click point is the start), then set the direction and length</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_GridshellLaths</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="402"/>
        <source>Gridshell laths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="409"/>
        <source>The laths of a geodesic web, flat with their nodes marked, their lengths between nodes, node IDs and crossing angles (export them with Export for the workshop): select a GeodesicWeb object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_MakeAdmissible</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="365"/>
        <source>Make admissible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="360"/>
        <source>Narrows the pattern and its panels to the widest width every panel passes: select an Admissibility object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Nest</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="388"/>
        <source>Nest on boards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="395"/>
        <source>Cuts the flat planks into stock-length pieces, joints staggered between neighbours, and places them onto boards or sheets of the stock catalogue (the one with the best yield unless you choose): select a FlatPanels object, then set the board, kerf, stock length and stagger</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Panels</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="303"/>
        <source>Panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="310"/>
        <source>Developable planks along a geodesic pattern, as B-spline ruled faces coloured by their offset from the surface: select a geodesic pattern</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Pattern</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="245"/>
        <source>Geodesic pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="250"/>
        <source>A family of geodesics at the plank width on a face: select a face, several faces or a mesh (the click point is on the source geodesic), then choose the method and the width</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_ShopDrawings</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="421"/>
        <source>Shop drawings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="416"/>
        <source>TechDraw sheets (A3) of the flat planks, each dimensioned with its ID and ruling marks, and a schedule sheet, kept up to date on every recompute: select a FlatPanels object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_ShortestGeodesic</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="149"/>
        <source>Shortest geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="144"/>
        <source>Shortest geodesic between two points of a face: select a face, several faces or a mesh (the click point is the start; a selected vertex, if any, is the end), then pick the end on the face</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Unroll</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="315"/>
        <source>Unroll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="322"/>
        <source>The exact developments of the panels, side by side in the XY plane: select a Panels object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Web</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="265"/>
        <source>Geodesic web</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="266"/>
        <source>Two or three families of geodesics crossing at a given angle (a gridshell&apos;s beams and joints): select a face, several faces or a mesh (the click point is on the first source geodesic)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
