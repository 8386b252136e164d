use <threadlib/threadlib.scad>;

tap("G1/2", 5);
