
rotate_extrude(angle=360) translate([20, 0])circle(d=5, $fn=30);
