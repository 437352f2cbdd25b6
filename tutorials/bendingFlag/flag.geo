// ---------------------------------------------------------------------------
// flag.geo: the Turek-Hron channel with a cylinder and an elastic flag,
// one cell thick
//
// The fluid domain of the Turek-Hron FSI benchmark: a channel 2.5 long and
// 0.41 high (x in [0, 2.5], y in [0, 0.41]), a cylinder of radius 0.05
// centred at (0.2, 0.2), and a flag 0.35 long and 0.02 thick fixed to the
// cylinder's rear: its lower and upper faces lie on y = 0.19 and y = 0.21,
// from where those lines meet the cylinder (the root, x = 0.2 + sqrt(0.05^2
// - 0.01^2)) to its tip face at x = 0.6.  The cylinder and the flag are
// holes in the fluid domain.  Triangles graded from flagSize at the flag and
// the cylinder to farSize in the channel, extruded one layer in z to prisms
// for OpenFOAM.
//
// Physical groups (the OpenFOAM patches and the cell zone):
//     inlet, outlet     x = 0 and x = 2.5
//     walls             the channel's bottom and top, y = 0 and y = 0.41
//     cylinder          the cylinder, outside the flag's root
//     flag              the flag's lower, upper and tip faces
//     frontAndBack      both z faces
//     domain            the volume
//
// Usage
//     gmsh -3 -format msh22 [-setnumber meshScale S] flag.geo -o flag.msh
//
//     meshScale (default 1) multiplies every mesh size: 3 gives the coarse
//     variant for quick tests (Allrun -coarse).  The other parameters below
//     may be set the same way.
// ---------------------------------------------------------------------------

// Parameters ------------------------------------------------------------------

If (!Exists(meshScale))  meshScale = 1;      EndIf  // multiplies all sizes
If (!Exists(thickness))  thickness = 0.01;   EndIf  // z extent (one cell)
If (!Exists(flagSize))   flagSize = 0.002;   EndIf  // cell size at flag, cylinder
If (!Exists(nearSize))   nearSize = 0.005;   EndIf  // cell size around them
If (!Exists(farSize))    farSize = 0.016;    EndIf  // cell size in the channel
If (!Exists(nearDist))   nearDist = 0.12;    EndIf  // flagSize to nearSize
If (!Exists(farDist))    farDist = 0.6;      EndIf  // nearSize to farSize

length = 2.5;           // channel
height = 0.41;
xc = 0.2;               // cylinder centre and radius
yc = 0.2;
radius = 0.05;
halfThick = 0.01;       // the flag's half thickness
xTip = 0.6;             // the flag's tip face
xRoot = xc + Sqrt(radius^2 - halfThick^2);

hFlag = flagSize*meshScale;
hNear = nearSize*meshScale;
hFar  = farSize*meshScale;

// Points ------------------------------------------------------------------------

Point(1) = {0,      0,      0};   // channel corners
Point(2) = {length, 0,      0};
Point(3) = {length, height, 0};
Point(4) = {0,      height, 0};

Point(5) = {xc, yc, 0};                       // cylinder centre
Point(6) = {xRoot, yc - halfThick, 0};        // flag root, lower
Point(7) = {xTip,  yc - halfThick, 0};        // flag tip, lower
Point(8) = {xTip,  yc + halfThick, 0};        // flag tip, upper
Point(9) = {xRoot, yc + halfThick, 0};        // flag root, upper
Point(10) = {xc, yc + radius, 0};             // cylinder top, front, bottom
Point(11) = {xc - radius, yc, 0};
Point(12) = {xc, yc - radius, 0};

// Curves ------------------------------------------------------------------------

Line(1) = {1, 2};       // bottom wall
Line(2) = {2, 3};       // outlet
Line(3) = {3, 4};       // top wall
Line(4) = {4, 1};       // inlet

Line(5) = {6, 7};       // flag, lower face
Line(6) = {7, 8};       // flag, tip face
Line(7) = {8, 9};       // flag, upper face
Circle(8) = {9, 5, 10};     // cylinder, from the flag's upper root round
Circle(9) = {10, 5, 11};    // the front to its lower root (each arc less
Circle(10) = {11, 5, 12};   // than a half turn)
Circle(11) = {12, 5, 6};

Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8, 9, 10, 11};
Plane Surface(1) = {1, 2};

// Sizes: graded with the distance from the flag and the cylinder ------------

Field[1] = Distance;
Field[1].CurvesList = {5, 6, 7, 8, 9, 10, 11};
Field[1].NumPointsPerCurve = 200;

Field[2] = Threshold;                 // flagSize to nearSize
Field[2].InField = 1;
Field[2].SizeMin = hFlag;
Field[2].SizeMax = hNear;
Field[2].DistMin = 0;
Field[2].DistMax = nearDist;

Field[3] = Threshold;                 // nearSize to farSize
Field[3].InField = 1;
Field[3].SizeMin = hNear;
Field[3].SizeMax = hFar;
Field[3].DistMin = nearDist;
Field[3].DistMax = farDist;

Field[4] = MathEval;                  // the one ramp, then the other
Field[4].F = Sprintf("F2 + F3 - %.17g", hNear);

Background Field = 4;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 6;  // Frontal-Delaunay

// One layer of prisms ------------------------------------------------------------

ext[] = Extrude {0, 0, thickness} { Surface{1}; Layers{1}; Recombine; };

// The side surfaces, picked by where they are (gmsh may reverse the order
// of the hole's curves): e below the smallest mesh size
e = 1e-6;
zMax = thickness + e;
inlet[]    = Surface In BoundingBox {-e, -e, -e, e, height + e, zMax};
outlet[]   = Surface In BoundingBox {length - e, -e, -e, length + e, height + e, zMax};
bottom[]   = Surface In BoundingBox {-e, -e, -e, length + e, e, zMax};
top[]      = Surface In BoundingBox {-e, height - e, -e, length + e, height + e, zMax};
flag[]     = Surface In BoundingBox {xRoot - e, yc - halfThick - e, -e,
                                     xTip + e, yc + halfThick + e, zMax};
cylinder[] = Surface In BoundingBox {xc - radius - e, yc - radius - e, -e,
                                     xc + radius + e, yc + radius + e, zMax};
If (#inlet[] != 1 || #outlet[] != 1 || #bottom[] != 1 || #top[] != 1 ||
    #flag[] != 3 || #cylinder[] != 4)
    Error("flag.geo: the side surfaces were not found as expected");
EndIf

Physical Surface("inlet")        = {inlet[]};
Physical Surface("outlet")       = {outlet[]};
Physical Surface("walls")        = {bottom[], top[]};
Physical Surface("cylinder")     = {cylinder[]};
Physical Surface("flag")         = {flag[]};
Physical Surface("frontAndBack") = {1, ext[0]};
Physical Volume("domain")        = {ext[1]};
