use <../LEGO.scad>;

block(
    width=4,
    length=2,
    type="slope"
);