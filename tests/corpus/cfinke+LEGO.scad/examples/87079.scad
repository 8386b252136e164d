use <../LEGO.scad>;

block(
    width=2,
    length=4,
    height=1/3,
    type="tile"
);