use <../LEGO.scad>;

block(
    width=1,
    length=4,
    height=3
);