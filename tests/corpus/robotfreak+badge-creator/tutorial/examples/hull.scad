
hull() {
    rotate([0,0,0]) translate([20,0, 0]) sphere(5);
    rotate([0,0,120]) translate([20,0, 0])  sphere(5);
    rotate([0,0,240]) translate([20,0, 0]) sphere(5);
    translate([ 0, 0,20]) sphere(5);
}
    