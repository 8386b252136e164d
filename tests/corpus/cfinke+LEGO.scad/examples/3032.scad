use <../LEGO.scad>;

block(
    width=4,
    length=6,
    height=1/3
);