use <../LEGO.scad>;

block(
    width=2,
    length=6,
    height=1/3
);