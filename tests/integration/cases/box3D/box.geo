// A box-shaped body inside a fixed box, tetrahedra finer at the body: the
// 3D test case of the rbfQuaternion integration tests.
SetFactory("OpenCASCADE");
Box(1) = {-4, -4, -4, 8, 8, 8};
Box(2) = {-1, -0.5, -0.3, 2, 1, 0.6};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

body[] = Surface In BoundingBox{-1.01, -0.51, -0.31, 1.01, 0.51, 0.31};
all[] = Boundary{ Volume{3}; };
outer[] = all[];
outer[] -= body[];

Physical Surface("body") = body[];
Physical Surface("outer") = outer[];
Physical Volume("fluid") = {3};

MeshSize{ PointsOf{ Volume{3}; } } = 1.2;
MeshSize{ PointsOf{ Surface{body[]}; } } = 0.2;
