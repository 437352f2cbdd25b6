// aircraft.geo: a small aircraft (fuselage, swept wing, horizontal and
// vertical tail, fused into one body) inside a fixed sphere, tetrahedra
// graded from the aircraft to the sphere; the 3D case of the rbfQuaternion
// tutorials (tutorials/aircraft).
//
// Axes: x from the nose to the tail, y to the right wing tip (the pitch
// axis), z up.  The aircraft is 12 long (nose at x = -5.5, tail at 6.5),
// its centre of gravity near the origin.
//
//     gmsh -3 -format msh22 [-setnumber NAME VALUE ...] aircraft.geo
//
// Patches (physical surfaces): aircraft (the whole body), outer (the sphere).

SetFactory("OpenCASCADE");

DefineConstant[
    meshScale       = {1,    Name "Mesh/meshScale (every size times this)"},
    hBody           = {0.17, Name "Mesh/hBody (size on the aircraft)"},
    hTip            = {0.085, Name "Mesh/hTip (size at the wing and tail tips)"},
    hOuter          = {4,    Name "Mesh/hOuter (largest size, at the sphere)"},
    grading         = {0.085, Name "Mesh/grading (size growth per unit distance)"},
    sphereRadius    = {40,   Name "Geometry/sphereRadius"},
    fuselageRadius  = {0.65, Name "Geometry/fuselageRadius"},
    wingSpan        = {11,   Name "Geometry/wingSpan"},
    wingRootChord   = {2.2,  Name "Geometry/wingRootChord"},
    wingTaper       = {0.4,  Name "Geometry/wingTaper (tip chord / root chord)"},
    wingSweep       = {25,   Name "Geometry/wingSweep (leading edge, degrees)"},
    wingDihedral    = {4,    Name "Geometry/wingDihedral (degrees)"},
    wingRootX       = {-1.3, Name "Geometry/wingRootX (root leading edge)"},
    wingZ           = {-0.25, Name "Geometry/wingZ (root chord line)"},
    nacaM           = {2,    Name "Geometry/nacaM (wing camber, % chord)"},
    nacaP           = {4,    Name "Geometry/nacaP (camber position, tenths)"},
    nacaT           = {12,   Name "Geometry/nacaT (thickness, % chord)"}
];

//------------------------------------------------------------------------------
// A NACA 4-digit section as a curve loop of two splines (upper surface from
// the trailing edge to the leading edge, lower surface back), sharp trailing
// edge.  In: secM, secP, secT (digits), secC (chord), secX, secY, secZ (the
// leading edge), secPlane (0: the section in the x-z plane at y = secY, a
// wing; 1: in the x-y plane at z = secZ, a fin).  Out: secLoop.

nSec = 24;     // points per side (cosine spacing)

Macro NacaSection
    m = secM/100; p = secP/10; t = secT/100;
    up[] = {};
    lo[] = {};
    // s = 0: the upper surface, i = 0 (trailing edge) to nSec (leading
    // edge); s = 1: the lower surface, without its two ends (shared)
    For s In {0:1}
        For i In {s:nSec - s}
            xc = 0.5*(1 + Cos(Pi*i/nSec));
            If (s == 1)
                xc = 1 - xc;
            EndIf
            yt = 5*t*(0.2969*Sqrt(xc) - 0.1260*xc - 0.3516*xc^2
                 + 0.2843*xc^3 - 0.1036*xc^4);
            yc = 0; dyc = 0;
            If (m > 0)
                If (xc < p)
                    yc = m/p^2*(2*p*xc - xc^2);
                    dyc = 2*m/p^2*(p - xc);
                Else
                    yc = m/(1 - p)^2*(1 - 2*p + 2*p*xc - xc^2);
                    dyc = 2*m/(1 - p)^2*(p - xc);
                EndIf
            EndIf
            th = Atan(dyc);
            sg = 1 - 2*s;
            px = xc - sg*yt*Sin(th);
            pz = yc + sg*yt*Cos(th);
            pt = newp;
            If (secPlane == 0)
                Point(pt) = {secX + secC*px, secY, secZ + secC*pz};
            Else
                Point(pt) = {secX + secC*px, secY + secC*pz, secZ};
            EndIf
            If (s == 0)
                up[] += pt;
            Else
                lo[] += pt;
            EndIf
        EndFor
    EndFor
    lo[] = {up[nSec], lo[], up[0]};
    c1 = newc; Spline(c1) = up[];
    c2 = newc; Spline(c2) = lo[];
    secLoop = newll; Curve Loop(secLoop) = {c1, c2};
Return

//------------------------------------------------------------------------------
// Fuselage: a profile revolved about the x axis, rounded nose, cylindrical
// middle, tapered tail cone

r = fuselageRadius;
fp[] = {};
fp[] += newp; Point(fp[#fp[]-1]) = {-5.5, 0, 0};
prof[] = {
    -5.47, 0.14*r,  -5.35, 0.38*r,  -5.1, 0.62*r,  -4.7, 0.82*r,
    -4.1, 0.95*r,   -3.3, r,        1.5, r,        2.8, 0.9*r,
    4.2, 0.62*r,    5.5, 0.36*r,    6.2, 0.22*r,   6.42, 0.12*r
};
For i In {0:#prof[]-1:2}
    fp[] += newp; Point(fp[#fp[]-1]) = {prof[i], prof[i+1], 0};
EndFor
fp[] += newp; Point(fp[#fp[]-1]) = {6.5, 0, 0};
fProfile = newc; Spline(fProfile) = fp[];
fAxis = newc; Line(fAxis) = {fp[#fp[]-1], fp[0]};
fLoop = newll; Curve Loop(fLoop) = {fProfile, fAxis};
fSurf = news; Plane Surface(fSurf) = {fLoop};
fRev[] = Extrude { {1, 0, 0}, {0, 0, 0}, 2*Pi } { Surface{fSurf}; };
fuselage = fRev[1];
Recursive Delete { Surface{fSurf}; }     // the profile, left by the revolution

//------------------------------------------------------------------------------
// Wing: NACA sections at the left tip, the root (y = 0, inside the
// fuselage) and the right tip, lofted with straight lines between them

halfSpan = wingSpan/2;
tipChord = wingTaper*wingRootChord;
tipX = wingRootX + halfSpan*Tan(wingSweep*Pi/180);
tipZ = wingZ + halfSpan*Tan(wingDihedral*Pi/180);

secM = nacaM; secP = nacaP; secT = nacaT; secPlane = 0;
secC = tipChord; secX = tipX; secY = -halfSpan; secZ = tipZ;
Call NacaSection;
wl1 = secLoop;
secC = wingRootChord; secX = wingRootX; secY = 0; secZ = wingZ;
Call NacaSection;
wl2 = secLoop;
secC = tipChord; secX = tipX; secY = halfSpan; secZ = tipZ;
Call NacaSection;
wl3 = secLoop;
wing = newv; Ruled ThruSections(wing) = {wl1, wl2, wl3};

//------------------------------------------------------------------------------
// Horizontal tail: NACA 0012, root chord 1.1, span 4, leading edge swept
// 30 degrees

secM = 0; secP = 0; secT = 12; secPlane = 0;
htX = 4.3; htZ = 0.15; htSpan = 4.2;
htTipX = htX + htSpan/2*Tan(30*Pi/180);
secC = 0.5; secX = htTipX; secY = -htSpan/2; secZ = htZ;
Call NacaSection;
hl1 = secLoop;
secC = 1.2; secX = htX; secY = 0; secZ = htZ;
Call NacaSection;
hl2 = secLoop;
secC = 0.5; secX = htTipX; secY = htSpan/2; secZ = htZ;
Call NacaSection;
hl3 = secLoop;
hTail = newv; Ruled ThruSections(hTail) = {hl1, hl2, hl3};

//------------------------------------------------------------------------------
// Vertical tail: NACA 0012 from z = 0 (inside the fuselage) to z = 2.1,
// leading edge swept 40 degrees

secPlane = 1;
vtX = 4.0; vtH = 2.1;
secC = 1.5; secX = vtX; secY = 0; secZ = 0;
Call NacaSection;
vl1 = secLoop;
secC = 0.6; secX = vtX + vtH*Tan(40*Pi/180); secY = 0; secZ = vtH;
Call NacaSection;
vl2 = secLoop;
vTail = newv; Ruled ThruSections(vTail) = {vl1, vl2};

//------------------------------------------------------------------------------
// One body, the sphere around it, the fluid between

body[] = BooleanUnion{ Volume{fuselage}; Delete; }
    { Volume{wing, hTail, vTail}; Delete; };
sphere = newv; Sphere(sphere) = {0, 0, 0, sphereRadius};
fluid[] = BooleanDifference{ Volume{sphere}; Delete; }{ Volume{body[]}; Delete; };

// The points the splines were drawn through, no part of the model
free[] = Point "*";
free[] -= PointsOf{ Volume{fluid[]}; };
Delete { Point{free[]}; }

R = 0.99*sphereRadius;
aircraft[] = Surface In BoundingBox{-R, -R, -R, R, R, R};
all[] = Boundary{ Volume{fluid[]}; };
outer[] = all[];
outer[] -= aircraft[];

Physical Surface("aircraft") = aircraft[];
Physical Surface("outer") = outer[];
Physical Volume("fluid") = fluid[];

//------------------------------------------------------------------------------
// Mesh sizes: hBody on the aircraft, hTip at the wing and tail tips, growing
// away from the aircraft by grading per unit distance up to hOuter (the
// size on the sphere); meshScale multiplies them all

MeshSize{ PointsOf{ Volume{fluid[]}; } } = meshScale*hOuter;
MeshSize{ PointsOf{ Surface{aircraft[]}; } } = meshScale*hBody;
e = 0.05;
tips[] = Point In BoundingBox{-10, -halfSpan - 1, -10, 10, -halfSpan + e, 10};
tips[] += Point In BoundingBox{-10, halfSpan - e, -10, 10, halfSpan + 1, 10};
tips[] += Point In BoundingBox{-10, -htSpan/2 - e, -10, 10, -htSpan/2 + e, 10};
tips[] += Point In BoundingBox{-10, htSpan/2 - e, -10, 10, htSpan/2 + e, 10};
tips[] += Point In BoundingBox{-10, -10, vtH - e, 10, 10, vtH + e};
MeshSize{ tips[] } = meshScale*hTip;

Field[1] = Distance;
Field[1].SurfacesList = {aircraft[]};
Field[2] = MathEval;
Field[2].F = Sprintf("%g*Min(%g + %g*F1, %g)", meshScale, hBody, grading, hOuter);
Background Field = 2;
