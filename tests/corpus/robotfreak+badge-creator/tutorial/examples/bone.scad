// Basiskurs OpenSCAD
// bone.scad
// (c) berlincreators.de

translate([-40,16,0]) circle(20);
translate([-40,-16,0]) circle(20);
translate([40,16,0]) circle(20);
translate([40,-16,0]) circle(20);
square([80,40], center=true);
