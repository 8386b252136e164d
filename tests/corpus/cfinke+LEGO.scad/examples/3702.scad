use <../LEGO.scad>;

block(
    width=1,
    length=8,
    horizontal_axle_holes=true,
    horizontal_axle_hole_shape="round",
);

