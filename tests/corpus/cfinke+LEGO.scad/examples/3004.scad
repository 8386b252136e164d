use <../LEGO.scad>;

block(
    width=1,
    length=2
);