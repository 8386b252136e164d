use <../LEGO.scad>;

block(
    width=1,
    length=1,
    height=2/3,
    type="slope"
);