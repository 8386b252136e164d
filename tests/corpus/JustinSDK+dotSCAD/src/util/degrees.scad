/**
* degrees.scad
*
* @copyright Justin Lin, 2020
* @license https://opensource.org/licenses/lgpl-3.0.html
*
* @see https://openhome.cc/eGossip/OpenSCAD/lib3x-degrees.html
*
**/ 

function degrees(radians) = radians * 57.29577951308233;