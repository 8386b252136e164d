use <../LEGO.scad>;

block(
    width=6,
    length=12,
    height=1/3
);