// A curved panel with a stiffening rib, the shipped 3D example part (examples/cad/README.md).
// Regenerate the STEP file with lcmsph's CAD helper (Gmsh's OpenCASCADE kernel):
//   build/lcmsph-cad convert examples/cad/curved_panel.geo examples/cad/curved_panel.step
// Lengths in millimetres. The panel is a cylindrical shell (inner radius R, thickness t) spanning
// `span` radians about the y axis, `length` long along y; the rib runs along y on its convex face at
// mid-span.
SetFactory("OpenCASCADE");
R = 500;          // inner radius of the shell
t = 4;            // shell thickness
span = 0.5;       // arc of the shell, rad (250 mm of arc at R)
length = 200;     // along y
rib_height = 20;  // above the shell's outer face
rib_t = 4;        // rib thickness

Cylinder(1) = {0, 0, 0, 0, length, 0, R + t, span};
Cylinder(2) = {0, 0, 0, 0, length, 0, R, span};
shell() = BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; };
// The rib: a plate standing on the outer face (sunk 1 mm into the shell so the two fuse into one solid),
// turned about y to mid-span. OpenCASCADE starts a cylinder's arc about y on the z axis and runs it
// towards +x; a turn by +a about y takes the x axis towards -z, so the box turns by -(pi/2 - span/2).
Box(3) = {R + t - 1, 0, -rib_t / 2, rib_height + 1, length, rib_t};
Rotate {{0, 1, 0}, {0, 0, 0}, -(Pi / 2 - span / 2)} { Volume{3}; }
part() = BooleanUnion{ Volume{shell()}; Delete; }{ Volume{3}; Delete; };
