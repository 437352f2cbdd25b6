// Half of the box3D case: a box-shaped body cut by the symmetry plane y = 0
// inside a fixed half box, tetrahedra finer at the body.  The half-model
// test of the rbfQuaternion integration tests (patch symmetry: the plane).
SetFactory("OpenCASCADE");
Box(1) = {-4, 0, -4, 8, 4, 8};
Box(2) = {-1, -0.5, -0.3, 2, 1, 0.6};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

body[] = Surface In BoundingBox{-1.01, -0.01, -0.31, 1.01, 0.51, 0.31};
sym[] = Surface In BoundingBox{-4.01, -0.01, -4.01, 4.01, 0.01, 4.01};
all[] = Boundary{ Volume{3}; };
outer[] = all[];
outer[] -= body[];
outer[] -= sym[];

Physical Surface("body") = body[];
Physical Surface("symmetry") = sym[];
Physical Surface("outer") = outer[];
Physical Volume("fluid") = {3};

MeshSize{ PointsOf{ Volume{3}; } } = 1.2;
MeshSize{ PointsOf{ Surface{body[]}; } } = 0.2;
