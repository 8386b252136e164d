// A mug: a cup with a C-shaped handle, half a torus whose ends sink into the wall.
$fn = 48;
difference() {
    cylinder(h = 10, r = 4);
    translate([0, 0, 1]) cylinder(h = 10, r = 3.4);
}
translate([3.7, 0, 5])
    rotate([90, 0, 0]) rotate([0, 0, -90])
        rotate_extrude(angle = 180, $fn = 24)
            translate([3, 0]) circle(r = 0.6, $fn = 12);
