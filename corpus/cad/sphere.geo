// A sphere of radius 1: one surface, no curve, genus 0. Its fun sheet alone gives no hex
// (paper Sect. 3, item 5); three planes through its centre are planned, and with the
// boundary's sheet their triple points are the cube-sphere's 7 blocks: the core (the three
// planes' sheets) and one per pair of a plane's sheet with another's on the boundary (6).
// Written with Gmsh's OpenCASCADE kernel: gmsh -0 sphere.geo -o sphere.step
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
