// A torus (major radius 2, minor 0.7): one surface, no curve, genus 1. Its fun sheet alone
// gives no hex (paper Sect. 3, item 5), and no sheets are planned for a genus above 0: the
// generator refuses it in one line at classification.
// Written with Gmsh's OpenCASCADE kernel: gmsh -0 torus.geo -o torus.step
SetFactory("OpenCASCADE");
Torus(1) = {0, 0, 0, 2, 0.7};
