// ---------------------------------------------------------------------------
// leaf.geo: a sycamore leaf inside a fixed circle, one cell thick
//
// A palmate blade with five lobes (terminal, two lateral, two basal), toothed
// margins and a short stalk (petiole), scaled so that its largest extent is
// leafLength and centred on the origin, inside a circle of radius outerRadius
// about the origin.  The plane is meshed with triangles graded from leafSize
// at the leaf to outerSize at the circle, then extruded one layer in z to
// prisms for OpenFOAM.
//
// The blade is a polar curve about the stalk junction, r(t) a smooth maximum
// of one bump per lobe, so the outline is star-shaped about that point and
// cannot intersect itself.  The teeth are placed by arc length along it:
// each tooth is a straight notch-tip-notch pair, its height fading to zero in
// the sinuses and at the stalk.
//
// Physical groups (the OpenFOAM patches and the cell zone):
//     leaf          the side walls of the leaf (blade and stalk)
//     outer         the side surface of the circle
//     frontAndBack  both z faces
//     domain        the volume
//
// Usage
//     gmsh -3 -format msh22 [-setnumber meshScale S] leaf.geo -o leaf.msh
//
//     meshScale (default 1) multiplies every mesh size: 3 gives the coarse
//     variant for quick tests (Allrun -coarse), 0.5 a finer one.  The other
//     parameters below may be set the same way (stalkLength and stalkWidth
//     are in the leaf's own units, before it is scaled to leafLength).
// ---------------------------------------------------------------------------

// Parameters ------------------------------------------------------------------

If (!Exists(meshScale))   meshScale = 1;     EndIf  // multiplies all sizes
If (!Exists(leafLength))  leafLength = 2;    EndIf  // largest extent of the leaf
If (!Exists(outerRadius)) outerRadius = 12;  EndIf  // radius of the circle
If (!Exists(thickness))   thickness = 0.1;   EndIf  // z extent (one cell)
If (!Exists(leafSize))    leafSize = 0.022;  EndIf  // cell size at the leaf
If (!Exists(outerSize))   outerSize = 0.75;  EndIf  // cell size at the circle
If (!Exists(stalkLength)) stalkLength = 0.4; EndIf  // 0: no stalk
If (!Exists(stalkWidth))  stalkWidth = 0.07; EndIf

hLeaf  = leafSize*meshScale;
hOuter = outerSize*meshScale;

// Shape, in the leaf's own units (the whole outline is rescaled below;
// 1 is about the length of the terminal lobe).
// Lobes: direction (radians from +x), length and angular half width
nLobes    = 5;
lobeDir[] = {Pi/2, Pi/2 - 0.95, Pi/2 + 0.95, Pi/2 - 2.0, Pi/2 + 2.0};
lobeLen[] = {1.0,  0.92,        0.92,        0.52,       0.52};
lobeWid[] = {0.75, 0.75,        0.75,        0.55,       0.55};
lobeTip   = 0.5;   // bump 1 - c|u| - (1 - c)u^2: c > 0 makes the tips pointed
blend     = 4;     // smooth maximum (p-norm) of the bumps: rounds the sinuses
rBase     = 0.12;  // radius of the blade around the stalk junction

toothPitch  = 0.085; // distance between tooth notches along the margin
toothHeight = 0.04;
toothSkew   = 0.15;  // tips lean towards the lobe apex (fraction of a pitch)

// The blade: a polar curve r(t) about the stalk junction (origin here) --------

If (stalkLength > 0)
    tA = -Pi/2 + Asin(0.5*stalkWidth/rBase);
Else
    tA = -Pi/2;
EndIf
tB = 3*Pi/2 - (tA + Pi/2);

nSample = 4000;
For i In {0:nSample}
    t = tA + (tB - tA)*i/nSample;
    rp = rBase^blend;
    pMax = 0;
    For k In {0:nLobes - 1}
        u = Fabs(t - lobeDir[k])/lobeWid[k];
        If (u < 1)
            bump = 1 - lobeTip*u - (1 - lobeTip)*u*u;
            rp += (lobeLen[k]*bump)^blend;
            pMax = Max(pMax, bump);
        EndIf
    EndFor
    r = rp^(1/blend);
    cx[i] = r*Cos(t);
    cy[i] = r*Sin(t);
    cr[i] = r;
    cp[i] = pMax;
    If (i == 0)
        cs[i] = 0;
    Else
        cs[i] = cs[i - 1] + Sqrt((cx[i] - cx[i - 1])^2 + (cy[i] - cy[i - 1])^2);
    EndIf
EndFor

// The margin: notches and tips at equal arc-length steps ---------------------
// The blade is cut into sections at the sinuses (the local minima of r), so
// that a notch sits at every sinus; each section gets a whole number of teeth.

cuts[] = {0};
For i In {1:nSample - 1}
    If (cr[i] < cr[i - 1] && cr[i] < cr[i + 1])
        If (cs[i] - cs[cuts[#cuts[] - 1]] > toothPitch &&
            cs[nSample] - cs[i] > toothPitch)
            cuts[] += i;
        EndIf
    EndIf
EndFor
cuts[] += nSample;

markS[] = {};  // arc length of each mark
markT[] = {};  // 1 for a tooth tip, 0 for a notch
nTooth = 0;
For c In {0:#cuts[] - 2}
    s0 = cs[cuts[c]];
    s1 = cs[cuts[c + 1]];
    nSec = Max(1, Floor((s1 - s0)/toothPitch + 0.5));
    For j In {0:2*nSec - 1}
        markS[] += s0 + 0.5*j*(s1 - s0)/nSec;
        markT[] += j % 2;
    EndFor
    nTooth += nSec;
EndFor
markS[] += cs[nSample];
markT[] += 0;
nMark = #markS[];

m = 0;
For i In {1:nSample}
    // (nested: a .geo condition evaluates all of its terms)
    If (m < nMark)
        If (markS[m] <= cs[i] + 1e-9)
            ds = cs[i] - cs[i - 1];
            f  = (markS[m] - cs[i - 1])/ds;
            px = cx[i - 1] + f*(cx[i] - cx[i - 1]);
            py = cy[i - 1] + f*(cy[i] - cy[i - 1]);
            If (markT[m] == 1)
                tx = (cx[i] - cx[i - 1])/ds;
                ty = (cy[i] - cy[i - 1])/ds;
                pm = cp[i - 1] + f*(cp[i] - cp[i - 1]);
                g  = Min(Max((pm - 0.3)/0.35, 0), 1);
                // irregular heights: a fixed pseudo-random factor per tooth
                h  = toothHeight*g*g*(3 - 2*g)*(0.55 + 0.45*Sin(1.2*m)^2);
                lean = toothSkew*(markS[m + 1] - markS[m - 1])*g;
                If (cr[i] < cr[i - 1])
                    lean = -lean;
                EndIf
                // outward normal of a counter-clockwise curve: (ty, -tx)
                px += h*ty + lean*tx;
                py += -h*tx + lean*ty;
            EndIf
            ox[m] = px;
            oy[m] = py;
            m += 1;
        EndIf
    EndIf
EndFor
nOut = m;
If (stalkLength == 0)
    nOut = m - 1;  // a closed blade: the last mark repeats the first
EndIf

If (stalkLength > 0)
    ox[nOut] = ox[nOut - 1];  oy[nOut] = -stalkLength;  nOut += 1;
    ox[nOut] = ox[0];         oy[nOut] = -stalkLength;  nOut += 1;
EndIf

// Scale to leafLength and centre on the origin ---------------------------------

xMin = ox[0]; xMax = ox[0]; yMin = oy[0]; yMax = oy[0];
For j In {1:nOut - 1}
    xMin = Min(xMin, ox[j]); xMax = Max(xMax, ox[j]);
    yMin = Min(yMin, oy[j]); yMax = Max(yMax, oy[j]);
EndFor
scale = leafLength/Max(xMax - xMin, yMax - yMin);
xMid  = 0.5*(xMin + xMax);
yMid  = 0.5*(yMin + yMax);

z0 = -0.5*thickness;

leafPoints[] = {};
For j In {0:nOut - 1}
    p = newp;
    Point(p) = {scale*(ox[j] - xMid), scale*(oy[j] - yMid), z0, hLeaf};
    leafPoints[] += p;
EndFor

leafCurves[] = {};
For j In {0:nOut - 1}
    c = newl;
    Line(c) = {leafPoints[j], leafPoints[(j + 1) % nOut]};
    leafCurves[] += c;
EndFor

Printf("leaf.geo: %g outline points, %g teeth, leaf %g x %g, scale %g",
    nOut, nTooth, scale*(xMax - xMin), scale*(yMax - yMin), scale);

// The circle --------------------------------------------------------------------

pc = newp; Point(pc) = {0, 0, z0, hOuter};
outerPoints[] = {};
For j In {0:3}
    p = newp;
    Point(p) = {outerRadius*Cos(j*Pi/2), outerRadius*Sin(j*Pi/2), z0, hOuter};
    outerPoints[] += p;
EndFor
outerCurves[] = {};
For j In {0:3}
    c = newl;
    Circle(c) = {outerPoints[j], pc, outerPoints[(j + 1) % 4]};
    outerCurves[] += c;
EndFor

outerLoop = newll; Curve Loop(outerLoop) = {outerCurves[]};
leafLoop  = newll; Curve Loop(leafLoop)  = {leafCurves[]};
plane = news;      Plane Surface(plane)  = {outerLoop, leafLoop};

// Mesh size: by distance from the leaf ----------------------------------------

Field[1] = Distance;
Field[1].CurvesList = {leafCurves[]};
Field[1].NumPointsPerCurve = 20;

Field[2] = Threshold;
Field[2].InField  = 1;
Field[2].SizeMin  = hLeaf;
Field[2].SizeMax  = hOuter;
Field[2].DistMin  = 0;
Field[2].DistMax  = outerRadius - 0.5*leafLength;

Background Field = 2;

Mesh.MeshSizeFromPoints        = 0;
Mesh.MeshSizeFromCurvature     = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 6;  // Frontal-Delaunay

// One layer of prisms in z --------------------------------------------------------

// ext[0]: the top face, ext[1]: the volume, ext[2..]: the sides, one per
// boundary curve of the plane in loop order (the circle first, then the leaf)
ext[] = Extrude {0, 0, thickness} { Surface{plane}; Layers{1}; Recombine; };

nOuterSides = #outerCurves[];
nLeafSides  = #leafCurves[];

Physical Surface("leaf")         = {ext[{2 + nOuterSides:1 + nOuterSides + nLeafSides}]};
Physical Surface("outer")        = {ext[{2:1 + nOuterSides}]};
Physical Surface("frontAndBack") = {plane, ext[0]};
Physical Volume("domain")        = {ext[1]};
