use <../LEGO.scad>;

block(
    width=6,
    length=2,
    type="slope"
);