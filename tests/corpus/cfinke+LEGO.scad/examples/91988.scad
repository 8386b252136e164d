use <../LEGO.scad>;

block(
    width=2,
    length=14,
    height=1/3
);