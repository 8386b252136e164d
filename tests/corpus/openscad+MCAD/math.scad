// MIT license

include <constants.scad>

function deg(angle) = 360*angle/TAU;

