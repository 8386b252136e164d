use <functions.scad>

plate();
