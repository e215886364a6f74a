// An L-shaped mounting bracket (millimetres), made by the project as the CAD example (docs/cli.md,
// "CAD input"): a base plate and an upright joined by a fillet along the inner corner, the outer
// corners of both plates rounded, two bolt holes through the base and a slot-like pair of holes
// through the upright (21 CAD faces). scripts/export-cad-example writes bracket.step from it with Gmsh's
// OpenCASCADE kernel.
SetFactory("OpenCASCADE");

Box(1) = {0, 0, 0, 60, 40, 8};     // base plate
Box(2) = {0, 0, 0, 8, 40, 44};     // upright
v() = BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; };

// Fillet along the inner corner (the edge x = 8, z = 8).
e() = Curve In BoundingBox{7.9, -1, 7.9, 8.1, 41, 8.1};
v() = Fillet{v(0)}{e()}{5};

// Round the base's far corners (vertical edges at x = 60) and the upright's top corners (edges at z = 44, parallel to x).
e() = Curve In BoundingBox{59.9, -0.1, -1, 60.1, 0.1, 9};
e() += Curve In BoundingBox{59.9, 39.9, -1, 60.1, 40.1, 9};
e2() = Curve In BoundingBox{-1, -0.1, 43.9, 9, 0.1, 44.1};
e3() = Curve In BoundingBox{-1, 39.9, 43.9, 9, 40.1, 44.1};
v() = Fillet{v(0)}{e(), e2(), e3()}{6};

// Bolt holes: two through the base, counterbored 3 mm deep, and two through the upright (21 CAD faces).
Cylinder(10) = {40, 12, -1, 0, 0, 10, 4};
Cylinder(11) = {40, 28, -1, 0, 0, 10, 4};
Cylinder(12) = {-1, 12, 30, 10, 0, 0, 4};
Cylinder(13) = {-1, 28, 30, 10, 0, 0, 4};
Cylinder(14) = {40, 12, 5, 0, 0, 4, 7};
Cylinder(15) = {40, 28, 5, 0, 0, 4, 7};
BooleanDifference{ Volume{v(0)}; Delete; }{ Volume{10:15}; Delete; }
