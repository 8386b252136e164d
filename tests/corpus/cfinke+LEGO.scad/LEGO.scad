/**
 * Derived from http://www.thingiverse.com/thing:5699
 *
 * LEGO, the LEGO logo, the Brick, DUPLO, and MINDSTORMS are trademarks of the LEGO Group. 2012 The LEGO Group.
 *
 * Copyright (c) 2015 Christopher Finke
 *
 * Permission is hereby granted, free of charge, to any person obtaining
 * a copy of this software and associated documentation files (the
 * "Software"), to deal in the Software without restriction, including
 * without limitation the rights to use, copy, modify, merge, publish,
 * distribute, sublicense, and/or sell copies of the Software, and to
 * permit persons to whom the Software is furnished to do so, subject to
 * the following conditions:
 *
 * The above copyright notice and this permission notice shall be
 * included in all copies or substantial portions of the Software.
 *
 * THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND,
 * EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF
 * MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND
 * NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE
 * LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION
 * OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION
 * WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
 */

/* [General] */

// Width of the block, in studs
block_width = 2;

// Length of the block, in studs
block_length = 6;

// Height of the block. A ratio of "1" is a standard LEGO brick height; a ratio of "1/3" is a standard LEGO plate height; "1/2" is a standard DUPLO plate.
block_height_ratio = 1; // [.33333333333:1/3, .5:1/2, 1:1, 1.5:1 1/2, 2:2, 3:3, 4:4, 5:5, 6:6, 7:7, 8:8, 9:9, 10:10]

// What type of block should this be? For type-specific options, see the "Wings," "Slopes," "Curves", and "Baseplates" tabs.
block_type = "brick"; // [brick:Brick, tile:Tile, wing:Wing, slope:Slope, curve:Curve, baseplate:Baseplate, round:Round, round-tile:Round Tile]

// What brand of block should this be? LEGO for regular LEGO bricks, Duplo for the toddler-focused larger bricks.
block_brand = "lego"; // [lego:LEGO, duplo:DUPLO]

// What stud type do you want?
stud_type = "solid"; // [solid:Solid, hollow:Hollow, open:Open]

// What type of block bottom do you want? Open blocks are the standard, closed bottom blocks can be used for stacking composite shapes.
block_bottom_type = "open"; // [closed:Closed, open:Open]

// Should the block wall include splines? Valid only for a open block bottom type.
include_wall_splines = "yes"; // [no:No, yes:Yes]

// Should the block include round horizontal holes like the LEGO Technic bricks have? (TODO: Depricate for horizontal_axle_holes?)
technic_holes = "no"; // [no:No, yes:Yes]

// Should the block include horizontal Technic axle holes? (See vertical_axle_hole_shape for shape)
horizontal_axle_holes = "no"; // [no:No, yes:Yes]

// Should the block include horizontal Technic cross-shaped axle holes?
horizontal_axle_hole_shape = "round"; // [round:Round, cross:Cross]

// Should the block include vertical Technic axle holes? (See vertical_axle_hole_shape for shape)
vertical_axle_holes = "no"; // [no:No, yes:Yes]

// Should the block include vertical Technic cross-shaped axle holes?
vertical_axle_hole_shape = "cross"; // [round:Round, cross:Cross]

// Create bottom posts, or not. No posts at the bottom adds space for custom content.
with_posts = true;

/* [Wings] */

// What type of wing? Full is suitable for the front of a plane, left/right are for the left/right of a plane.
wing_type = "full"; // [full:Full, left:Left, right:Right]

// The number of studs across the narrower end of the wing. `width` is the equivalent for the wide end of the wing.
wing_end_width = 2;

// On the wide end of the wing, how many rows of studs should be placed before the first shorter row of studs?
wing_base_length = 3;

// Should the wing edges be notched to accept studs below?
wing_stud_notches = "yes"; // [yes:Yes, no:No]

/* [Slopes] */

// How many rows of studs should be left before the slope?
slope_stud_rows = 1;

// How much vertical height should be left at the end of the slope? e.g, a value of zero means the slope reaches the bottom of the block. A value of 1 means that for a block with height 2, the slope reaches halfway down the block.
slope_end_height = 0;

// Should studs be placed on the sloped surface?
slope_studs = "no"; // [no:No, yes:Yes]

/* [Curves] */

// How many rows of studs should be left before the curve?
curve_stud_rows = 5;

// Should the curve be convex or concave?
curve_type = "concave"; // [concave:Concave, convex:Convex]

// How much vertical height should be left at the end of the curve? e.g, a value of zero means the curve reaches almost to the bottom of the block. A value of 1 means that for a block with height 2, the curve reaches halfway down the block.
curve_end_height = 0;

/* [Baseplates] */

// If you want a roadway, how wide should it be (in studs)? A roadway is a smooth (non-studded) section of a baseplate.
roadway_width = 0;

// How long should the roadway be?
roadway_length = 0;

// Where should the roadway start (x-value)? A value of zero puts the roadway at the far left side of the plate.
roadway_x = 0;

// Where should the roadway start (y-value)? A value of zero puts the roadway at the front of the plate.
roadway_y = 0;

// Should the road be inverted? Useful for minifigure display with one row of studs on the middle.
roadway_invert = false; // [false:False, true:True]

/* [Stud matrix] */

// The stud matrix is a collection of (x,y) positions to explicity
// draw (or omit) selected studs.  Naturally, it's also clipped by the
// brick itself (no Studs in Space-ace-ce-e!). This isn't that useful
// for making real bricks, but it's handy for some specialized
// situations.

// The interaction with a roadway can be a little tricky to
// understand, particularly with inversion of either. So either figure
// things out experimentally or stick with just a stud matrix or just
// a roadway, but not both.

// It would be nice if we could just parameterize a list of (X,Y)
// positions to define the stud matrix, but the OpenSCAD customizer
// doesn't have a way to do that. Instead, we define the matrix as a
// single string representing a collection of rows, with each
// character representing a column position in the row. The rows in
// the string are all the same length, but that can be different from
// either dimension of the brick.

// An asterisk (*) means "yes" and any other character means "no". Newlines
// will be ignored, so it would make sense to define your matrix as a visual
// representation of the brick, like this, for a 3x3 brick with the middle stud
// missing:
//
// ***
// *_*
// ***
//
// Any (x,y) position that is beyond the end of a logical row in the
// string or beyond the entire string is taken as not having an
// asterisk in that position. That way, you can define just enough
// string to get the studs you want without having to cover the entire
// brick dimensions. For example, you could supply the string
// "*.*.* .***." with a stud_matrix_columns value of 6.

// A single string representing rows of stud position, automatically wrapping to subsequent rows. An asterisk means "put a stud there"; any other character means "omit the stud there". Newlines will be ignored.
stud_matrix_string = "";

// How many columns per row in the stud matrix string? Not directly related to the size of the baseplate.
stud_matrix_columns = 0;

// Should the stud matrix be inverted? Asterisk for studs to be removed.
stud_matrix_invert = false; // [false:False, true:True]

// Overall drawing has the larger dimension horizontal. Use this to quickly swap the X and Y understanding of the stud matrix.
stud_matrix_swapxy = false; // [false:False, true:True]

/* [Round] */

// If the brick is `type=round`, what should the corner radius be, in studs? The default makes for a circular brick.
round_radius = 3;

// Should the rounded edges be notched to accept studs below?
round_stud_notches = "yes"; // [yes:Yes, no:No]

/* [SNOT] */

// SNOT means Studs Not On Top -- bricks with alternative stud configurations.
// Put studs on the top and bottom?
dual_sided = "no"; // [no:No, yes:Yes]

// Instead of both sides having studs, both sides can have no studs.
dual_bottom = "no"; // [no:No, yes:Yes]

/* [Printer-Specific] */

// Should extra reinforcement be included to make printing on an FDM printer easier? Ignored for tiles, since they can easily be printed upside-down and don't need the reinforcement. Recommended for block heights greater than 1 or for Duplo bricks.
use_reinforcement = "no"; // [no:No, yes:Yes]

// If your printer prints the blocks correctly except for the stud diameter, use this variable to resize just the studs for your printer. A value of 1.05 will print the studs 105% wider than standard.
stud_rescale = 1.00; // [0.51:0.01:1.49]
//stud_rescale = 1.03 * 1;  // Creality Ender 3 Pro, PLA
//stud_rescale = 1.0475 * 1; // Orion Delta, T-Glase
//stud_rescale = 1.022 * 1; // Orion Delta, ABS

// Rescale factor to resize the splines length on the walls. A value of 0.9 will print the walls splines with 90% of the standard length.
wall_splines_rescale = 1.00;
//wall_splines_rescale = 0.3; // Bambu Lab A1 Mini, PETG

// If you want stud tops to be curved, specify a value between 0 and 1, where 0 is no roundness and 1 is very round
stud_top_roundness = 0.2; // [0:0.01:1]

// When scaling bricks up, we want the tolerances to remain static values. This allows for scaling the brick sizes without affecting tolerances.
scale = 1.0; // [0.01:0.01:100.00]

block(
    width=block_width,
    length=block_length,
    height=block_height_ratio,
    type=block_type,
    brand=block_brand,
    stud_type=stud_type,
    block_bottom_type=block_bottom_type,
    include_wall_splines=(include_wall_splines=="yes"),
    wall_splines_rescale=wall_splines_rescale,
    horizontal_holes=(technic_holes=="yes"),
    horizontal_axle_holes=(horizontal_axle_holes=="yes"),
    horizontal_axle_hole_shape=horizontal_axle_hole_shape,
    vertical_axle_holes=(vertical_axle_holes=="yes"),
    vertical_axle_hole_shape=vertical_axle_hole_shape,
    reinforcement=(use_reinforcement=="yes"),
    wing_type=wing_type,
    wing_end_width=wing_end_width,
    wing_base_length=wing_base_length,
    stud_notches=(block_type == "wing" && wing_stud_notches=="yes") || ((block_type == "round" || block_type == "round-tile") && round_stud_notches=="yes"),
    slope_stud_rows=slope_stud_rows,
    slope_end_height=slope_end_height,
    slope_studs=(slope_studs=="yes"),
    curve_stud_rows=curve_stud_rows,
    curve_type=curve_type,
    curve_end_height=curve_end_height,
    roadway_width=roadway_width,
    roadway_length=roadway_length,
    roadway_x=roadway_x,
    roadway_y=roadway_y,
    roadway_invert=roadway_invert,
    round_radius=round_radius,
    stud_rescale=stud_rescale,
    stud_top_roundness=stud_top_roundness,
    dual_sided=(dual_sided=="yes"),
    dual_bottom=(dual_bottom=="yes"),
    with_posts=with_posts,
    stud_matrix_string=stud_matrix_string,
    stud_matrix_columns=stud_matrix_columns,
    stud_matrix_invert=stud_matrix_invert,
    stud_matrix_swapxy=stud_matrix_swapxy,
    scale=scale
);

module block(
    width=1,
    length=2,
    height=1,
    type="brick",
    brand="lego",
    stud_type="solid",
    block_bottom_type="open",
    include_wall_splines=true,
    wall_splines_rescale=1.0,
    horizontal_holes=false,
    horizontal_axle_holes=false,
    horizontal_axle_hole_shape="round",
    vertical_axle_holes=false,
    vertical_axle_hole_shape="cross",
    reinforcement=false,
    wing_type="full",
    wing_end_width=2,
    wing_base_length=2,
    stud_notches=false,
    slope_stud_rows=1,
    slope_end_height=0,
    slope_studs=false,
    curve_stud_rows=1,
    curve_type="concave",
    curve_end_height=0,
    roadway_width=0,
    roadway_length=0,
    roadway_x=0,
    roadway_y=0,
    roadway_invert=false,
    round_radius=0,
    stud_rescale=1,
    stud_top_roundness=0.2,
    dual_sided=false,
    dual_bottom=false,
    with_posts=true,
    stud_matrix_string="",
    stud_matrix_columns=0,
    stud_matrix_invert=false,
    stud_matrix_swapxy=false,
    scale=1.0,
    $fs=.1,
    $fa=1
    ) {
    overlap_for_clean_previews = 0.01;

    // Brand-independent measurements.
    wall_play = 0.1; // When bricks are next to each other, how much space is between the outer walls?
    stud_play = 0.03; // The amount of space between the edge of a stud and the edge of a post wall or spline that it is locked into.
    bar_play = 0.01; // The amount of space between a bar and a hollow stud wall that it is pressed into.

    // Stud spacing and stud diameter are the measurements that most other measurements rely on.
    stud_spacing=(brand == "lego" ? 8 : 8 * 2) * scale;
    stud_diameter=(brand == "lego" ? 4.8 : 9.40) * scale;
    stud_height=(brand == "lego" ? 1.8 : 4.5) * scale;

    wall_thickness_with_splines=(brand == "lego" ? 1.2 : 1.6) * scale;

    horizontal_hole_wall_thickness = 1 * 1 * scale;

    // The interior post area will always have a diameter of stud_diameter, but the post wall needs to get wider than just
    // scaling it linearly would do, since we want to leave a constant amount of space between the interlocking stud and the
    // post wall, rather than allowing that space to scale linearly.
    distance_from_post_center_to_stud_center = sqrt( 2 * ( ( stud_spacing - wall_play ) - ( ( stud_spacing / 2 ) - wall_play ) ) ^ 2 );

    post_wall_thickness = (brand == "lego" ? ( distance_from_post_center_to_stud_center - ( stud_diameter / 2 ) - stud_play - ( stud_diameter / 2 ) ) : 1 * scale );

    // A hollow stud should accept a bar with a press fit. A bar is normally 3.18mm in diameter, so a 1x sized hollow stud should
    // have a 3.2mm diameter opening. When scaled, it should maintain that static difference so that a 5x scaled bar (15.9mm) press
    // fits into a 5x scaled hollow stud (15.9 + 0.02mm diameter).
    //
    // Duplo hollow studs are measured to have a 1.4mm thick wall, so hollow_stud_inner_diameter = stud_diameter - ( 2 * 1.4 ) for Duplo.
    hollow_stud_inner_diameter = (brand == "lego" ? ( 3.18 * scale + ( bar_play * 2 ) ) : 6.5 * scale);

    block_height=compute_block_height(type, brand) * scale;

    post_diameter=(brand == "lego" ? stud_diameter + ( 2 * post_wall_thickness ) : 13.1 * scale );

    // Posts don't reach the bottom of the brick. How far are they offset from the bottom?
    post_offset = 0; /* Disable this, since it makes printing much harder and doesn't offer any real benefit. If we were to enable it, it would be: ( brand == "lego" ? .2 : 2 ) * scale; */

    reinforcing_width = (brand == "lego" ? 0.7 : 1) * scale;

    real_include_wall_splines = block_bottom_type == "open" && include_wall_splines && ( width > 1 || length > 1 || ( type != "round" && type != "round-tile" ) );

    // For LEGO-style bricks, scaling is taken into account by the spline length being calculated as a function of other scaled values.
    // The "length" is the amount that the spline sticks into the empty space of the brick.
    theoretical_spline_length = ( ( stud_spacing / 2 ) - wall_play - wall_thickness_with_splines - stud_play - ( stud_diameter / 2 ) );

    // If splines are not included (like they weren't in older bricks), make the wall thicker to make up for that missing material so that
    // studs still fit properly into the space.
    wall_thickness = ( include_wall_splines ? wall_thickness_with_splines : wall_thickness_with_splines + theoretical_spline_length );

    spline_length = ( include_wall_splines ? theoretical_spline_length * wall_splines_rescale : 0 );

    // The "thickness" is the distance the spline shares with the brick wall.
    spline_thickness = (brand == "lego" ? 0.7 : 1) * scale;

    // The pin on a 2x1 brick needs to be the right diameter so that its edge makes a square with the splines.
    pin_radius = stud_spacing - wall_play - wall_thickness - spline_length - stud_diameter - (2 * stud_play);

    pin_diameter=(brand == "lego" ? (pin_radius * 2) : 3 * 2 * scale);

    horizontal_hole_diameter = (brand == "lego" ? 4.8 : 4.8 * 2) * scale;
    horizontal_hole_z_offset = (brand == "lego" ? 5.8 : 5.8 * 2) * scale;
    horizontal_hole_bevel_diameter = (brand == "lego" ? 6.2 : 6.2 * 2) * scale;
    horizontal_hole_bevel_depth = (brand == "lego" ? 0.9 : 0.9 * 1.5 / 1.2 ) * scale;

    // Duplo axle dimensions are based on "Early Simple Machines Set 9656"
    axle_spline_width = (brand == "lego" ? 2.0 : 3.10) * scale;
    axle_diameter = (brand == "lego" ? 5 * 1 : 7.25) * scale;

    // Ensure that width is always less than or equal to length.
    real_width = ((type == "wing" || type == "slope") ? width : min(width, length) );
    real_length = ((type == "wing" || type == "slope")  ? length : max(width, length) );
    real_height = compute_real_height(type, height);

    // Horizontal hole rows are spaced one brick-height apart. For bricks, height already
    // counts brick units; a baseplate's height counts plate units (1.3mm for LEGO), so
    // convert its physical thickness into whole brick-height layers.
    horizontal_hole_layer_height = (type == "baseplate" ? compute_block_height("brick", brand) * scale : block_height);
    horizontal_hole_layers = (type == "baseplate" ? floor(real_height * block_height / horizontal_hole_layer_height) : height);

    // For baseplates and dual-sided blocks, the roof spans the full (clamped) block height so the block stays solid.
    // block_height and real_height are already scaled, so only the fixed 1mm thickness needs to be multiplied by scale.
    roof_thickness = (type == "baseplate" || dual_sided ? block_height * real_height : 1 * scale);

    // Ensure that the wing end width is even if the width is even, odd if odd, and a reasonable value.
    real_wing_end_width = (wing_type == "full"
        ?
        min(real_width - 2, ((real_width % 2 == 0) ?
            (max(2, (
                wing_end_width % 2 == 0 ?
                (wing_end_width)
                :
                (wing_end_width-1)
            )))
            :
            (max(1, (
                wing_end_width % 2 == 0 ?
                (wing_end_width-1)
                :
                (wing_end_width)
            )))
        ))
        :
        (min(real_width-1, max(1, wing_end_width))) // Half-wing
    );

    // Ensure that the base length is a reasonable value.
    real_wing_base_length = min(real_length-1, max(1, wing_base_length));

    // Validate all the rest of the arguments.
    real_slope_end_height = max(0, min(real_height - 1/3, slope_end_height));
    real_slope_stud_rows = min(real_length - 1, slope_stud_rows);
    real_curve_stud_rows = max(0, curve_stud_rows);
    real_curve_type = (curve_type == "convex" ? "convex" : "concave");
    real_curve_end_height = max(0, min(real_height - 1/3, curve_end_height));
    real_horizontal_axle_holes = (horizontal_axle_holes || horizontal_holes) && ((type == "baseplate" && real_height >= 8) || (( type != "baseplate" ) && real_height >= 1)) && !dual_sided;
    real_vertical_axle_holes = vertical_axle_holes && real_width > 1;
    real_reinforcement = reinforcement && type != "baseplate" && ( type != "tile" && type != "round-tile" ) && !dual_sided;

    real_roadway_width = max(0, min(roadway_width, real_width));
    real_roadway_length = max(0, min(roadway_length, real_length));
    real_roadway_x = max(0, min(real_length - real_roadway_length, roadway_x));
    real_roadway_y = max(0, min(real_width - real_roadway_width, roadway_y));

    real_stud_notches = stud_notches && !dual_sided;
    real_dual_sided = dual_sided && type != "curve" && type != "slope" && type != "tile" && type != "round-tile";
    real_dual_bottom = dual_bottom && !real_dual_sided && type != "curve" && type != "slope";

    total_studs_width = (stud_diameter * stud_rescale * real_width) + ((real_width - 1) * (stud_spacing - (stud_diameter * stud_rescale)));
    total_studs_length = (stud_diameter * stud_rescale * real_length) + ((real_length - 1) * (stud_spacing - (stud_diameter * stud_rescale)));

    total_posts_width = (post_diameter * (real_width - 1)) + ((real_width - 2) * (stud_spacing - post_diameter));
    total_posts_length = (post_diameter * (real_length - 1)) + ((real_length - 2) * (stud_spacing - post_diameter));

    total_axles_width = (axle_diameter * (real_width - 1)) + ((real_width - 2) * (stud_spacing - axle_diameter));
    total_axles_length = (axle_diameter * (real_length - 1)) + ((real_length - 2) * (stud_spacing - axle_diameter));

    total_pins_width = (pin_diameter * (real_width - 1)) + max(0, ((real_width - 2) * (stud_spacing - pin_diameter)));
    total_pins_length = (pin_diameter * (real_length - 1)) + max(0, ((real_length - 2) * (stud_spacing - pin_diameter)));

    overall_length = (real_length * stud_spacing) - (2 * wall_play);
    overall_width = (real_width * stud_spacing) - (2 * wall_play);

    // On 1x1 round bricks, the bottom gap should be big enough that it can be pressed down between the studs of another brick.
    // On any other tiles, it should be 0.4, scaled appropriately.
    bottom_gap_height = (
        brand == "lego"
            ?
            (
                ( ( type == "round" || type == "round-tile" ) && width == 1 && length == 1 )
                ?
                stud_height + stud_play
                :
                (
                    ( type == "tile" || type == "round-tile" )
                    ?
                    0.4 * scale
                    :
                    0
                )
            )
            :
            0
    );

    diagonal_stud_spacing = sqrt( 2 ) * stud_spacing;
    diagonal_distance_between_stud_edges = diagonal_stud_spacing - stud_diameter;

    // On 1x1 round bricks, the bottom gap should be wide enough that it can be pressed down between the studs of another brick.
    // On any other tiles, it should be 0.4, scaled appropriately.
    bottom_gap_width = (
        brand == "lego"
            ?
            (
                ( ( type == "round" || type == "round-tile" ) && width == 1 && length == 1 )
                ?
                ( overall_length + ( 2 * stud_play ) - diagonal_distance_between_stud_edges ) / 2
                :
                (
                    ( type == "tile" || type == "round-tile" )
                    ?
                    0.4 * scale
                    :
                    0
                )
            )
            :
            0
    );

    wing_slope = (wing_type == "full" ?
        ((real_width - (real_wing_end_width + 1)) / 2) / (real_length - (real_wing_base_length - 1))
        :
        (real_width - (real_wing_end_width)) / (real_length - (real_wing_base_length - 1))
    );

    // trying to round the corners more then the width of the results in broken geometry
    // TODO allow setting each corner's rounding radius?
    max_round = min(real_width, real_length) / 2;
    real_rounding = round_radius > 0 ? min(max_round,round_radius) : max_round;
    round_distance = real_rounding * stud_spacing - wall_play;

    // Strip newlines out of the stud matrix string.
    real_stud_matrix_string = char_replace( stud_matrix_string, "\n", "" );

    translate([-overall_length/2, -overall_width/2, 0]) // Comment to position at 0,0,0 instead of centered on X and Y.
        union() {
            difference() {
                union() {
                    /**
                     * Include any union()s that should come before the final difference()s.
                     */

                    // The mass of the block.
                    difference() {
                        cube([overall_length, overall_width, real_height * block_height]);

                        // Subtract everything underneath the brick in the open area, where pins, posts, and splines will be added.
                        if (block_bottom_type == "open") {
                            if ((type == "round" || type == "round-tile") && width == 1 && length == 1) {
                                // A 1x1 round brick's cavity is circular, matching the clutch ring's outer
                                // wall; a square cavity would leave paper-thin shell slivers at the diagonals.
                                translate([overall_length / 2, overall_width / 2, -roof_thickness]) {
                                    cylinder(d = stud_diameter + (2 * stud_play) + (wall_thickness * 2), h = block_height * real_height);
                                }
                            } else {
                                translate([wall_thickness,wall_thickness,-roof_thickness]) {
                                    cube([overall_length-wall_thickness*2,overall_width-wall_thickness*2,block_height*real_height]);
                                }
                            }
                        }

                        // Subtract the gap around the bottom edge if it's a tile.
                        if (bottom_gap_height > 0 && bottom_gap_width > 0) {
                            if ((type == "round" || type == "round-tile") && width == 1 && length == 1) {
                                // The gap width is derived from the diagonal distance to the four surrounding
                                // studs, so on a round brick the gap must be inset radially; a square-ring cut
                                // would leave the diagonals -- exactly where the studs sit -- at full radius.
                                translate([overall_length / 2, overall_width / 2, 0]) difference() {
                                    cylinder(d = overall_length + overlap_for_clean_previews, h = bottom_gap_height);
                                    cylinder(d = overall_length - (2 * bottom_gap_width), h = bottom_gap_height);
                                }
                            } else {
                                difference() {
                                    cube([overall_length, overall_width, bottom_gap_height]);
                                    translate([bottom_gap_width,bottom_gap_width,0]) {
                                        cube([overall_length - ( 2 * bottom_gap_width ), overall_width - ( 2 * bottom_gap_width ), bottom_gap_height]);
                                    }
                                }
                            }
                        }
                    }

                    // The studs on top of the block (if it's not a tile).
                    if ( type != "tile" && type != "round-tile" && !real_dual_bottom ) {
                        translate([stud_diameter * stud_rescale / 2, stud_diameter * stud_rescale / 2, 0])
                        translate([(overall_length - total_studs_length)/2, (overall_width - total_studs_width)/2, 0]) {
                            for (ycount=[0:real_width-1]) {
                                for (xcount=[0:real_length-1]) {
                                    if (!skip_this_stud(xcount, ycount)) {
                                        translate([xcount*stud_spacing,ycount*stud_spacing,block_height*real_height]) stud();
                                    }
                                }
                            }
                       }
                    }

                    // Interior splines to catch the studs.
                    if (real_include_wall_splines) {
                      translate([stud_spacing / 2 - wall_play - (spline_thickness/2), 0, 0]) for (xcount = [0:real_length-1]) {
                          translate([0,wall_thickness,0]) translate([xcount * stud_spacing, 0, 0]) cube([spline_thickness, spline_length, real_height * block_height]);
                          translate([xcount * stud_spacing, overall_width - wall_thickness -  spline_length, 0]) cube([spline_thickness, spline_length, real_height * block_height]);
                      }

                      translate([0, stud_spacing / 2 - wall_play - (spline_thickness/2), 0]) for (ycount = [0:real_width-1]) {
                          translate([wall_thickness,0,0]) translate([0, ycount * stud_spacing, 0]) cube([spline_length, spline_thickness, real_height * block_height]);
                          translate([overall_length - wall_thickness -  spline_length, ycount * stud_spacing, 0]) cube([spline_length, spline_thickness, real_height * block_height]);
                      }
                    }

                    if (type != "baseplate" && block_bottom_type == "open" && real_width > 1 && real_length > 1 && !real_dual_sided && roof_thickness < block_height * height) {
                        // Reinforcements and posts
                        translate([post_diameter / 2, post_diameter / 2, 0]) {
                            translate([(overall_length - total_posts_length)/2, (overall_width - total_posts_width)/2, 0]) {
                                union() {
                                    // Posts
                                    if(with_posts) {
                                        for (ycount=[1:real_width-1]) {
                                            for (xcount=[1:real_length-1]) {
                                                translate([(xcount-1)*stud_spacing,(ycount-1)*stud_spacing,0]) post(real_vertical_axle_holes && !skip_this_vertical_axle_hole(xcount, ycount));
                                            }
                                        }
                                    }

                                    // Reinforcements
                                    if (real_reinforcement) {
                                        difference() {
                                            union() {
                                                for (ycount=[1:real_width-1]) {
                                                    for (xcount=[1:real_length-1]) {
                                                        translate([(xcount-1)*stud_spacing,(ycount-1)*stud_spacing,0]) reinforcement();
                                                    }
                                                }
                                            }

                                            for (ycount=[1:real_width-1]) {
                                                for (xcount=[1:real_length-1]) {
                                                    translate([(xcount-1)*stud_spacing,(ycount-1)*stud_spacing,-0.5]) cylinder(r=post_diameter/2-0.1, h=real_height*block_height+0.5);
                                                }
                                            }
                                        }
                                    }
                                }
                            }
                        }
                    }

                    if (type != "baseplate" && block_bottom_type == "open" && (real_width == 1 || real_length == 1) && real_width != real_length && !real_dual_sided && roof_thickness < block_height * height) {
                        // Pins
                        if (real_width == 1) {
                            translate([(pin_diameter/2) + (overall_length - total_pins_length) / 2, overall_width/2, 0]) {
                                for (xcount=[1:real_length-1]) {
                                    translate([(xcount-1)*stud_spacing,0,0]) cylinder(r=pin_diameter/2,h=block_height*real_height);
                                }
                            }
                        }
                        else {
                            translate([overall_length/2, (pin_diameter/2) + (overall_width - total_pins_width) / 2, 0]) {
                                for (ycount=[1:real_width-1]) {
                                    translate([0,(ycount-1)*stud_spacing,0]) cylinder(r=pin_diameter/2,h=block_height*real_height);
                                }
                            }
                        }
                    }

                    if (real_horizontal_axle_holes) {
                        // The holes for the horizontal axles.
                        // 1-length bricks have the hole underneath the stud.
                        // >1-length bricks have the holes between the studs.
                        for (height_index = [0 : horizontal_hole_layers - 1]) {
                            translate([horizontal_holes_x_offset(), overall_width, height_index * horizontal_hole_layer_height])
                            translate([(overall_length - total_studs_length)/2, 0, 0]) {
                            for (axle_hole_index=[horizontal_hole_start_index() : horizontal_hole_end_index()]) {
                                if (!skip_this_horizontal_hole(axle_hole_index, height_index)) {
                                        translate([axle_hole_index*stud_spacing,0,horizontal_hole_z_offset]) rotate([90, 0, 0])  cylinder(r=horizontal_hole_diameter/2 + horizontal_hole_wall_thickness, h=overall_width);
                                    }
                                }
                            }
                        }
                    }
                }


                /**
                 * Include any differences from the basic brick here.
                 */

                // If the studs are hollow or have through-holes, remove those parts here.
                if ( type != "tile" && type != "round-tile" && ( stud_type == "hollow" || stud_type == "open" ) ) {
                    translate([stud_diameter * stud_rescale / 2, stud_diameter * stud_rescale / 2, 0]) {
                        translate([(overall_length - total_studs_length)/2, (overall_width - total_studs_width)/2, 0]) {
                            for (ycount=[0:real_width-1]) {
                                for (xcount=[0:real_length-1]) {
                                    if (!skip_this_stud(xcount, ycount)) {
                                        translate([xcount*stud_spacing,ycount*stud_spacing,block_height*real_height]) {
                                            if ( stud_type == "hollow" ) {
                                                cylinder( r = ( hollow_stud_inner_diameter * stud_rescale ) / 2, h = stud_height + overlap_for_clean_previews );
                                            } else if ( stud_type == "open" ) {
                                                translate( [ 0, 0, -roof_thickness - overlap_for_clean_previews ] ) {
                                                    cylinder( r = ( hollow_stud_inner_diameter * stud_rescale ) / 2, h = stud_height + roof_thickness + ( 2 * overlap_for_clean_previews ) );
                                                }
                                            }
                                        }
                                    }
                                }
                            }
                        }
                    }
                }

                if (real_vertical_axle_holes) {
                    if (real_width > 1 && real_length > 1) {
                        translate([axle_diameter / 2, axle_diameter / 2, 0]) {
                            translate([(overall_length - total_axles_length)/2, (overall_width - total_axles_width)/2, 0]) {
                                for (ycount = [ 1 : real_width - 1 ]) {
                                    for (xcount = [ 1 : real_length - 1]) {
                                        if (!skip_this_vertical_axle_hole(xcount, ycount)) {
                                            translate([(xcount-1)*stud_spacing,(ycount-1)*stud_spacing,-block_height/2]) axle_hole(vertical_axle_hole_shape, (real_height+1)*block_height);
                                        }
                                    }
                                }
                            }
                        }
                    }
                }

                if (type == "wing") {
                    if (wing_type == "full" || wing_type == "right")  {
                        translate([0, 0, -0.5]) linear_extrude(block_height * real_height + stud_height + 1) polygon(points=[
                            [stud_spacing * (real_wing_base_length-1), -0.01],
                            [overall_length + 0.01, -0.01],
                            [overall_length + 0.01, (wing_type == "full" ?
                                (overall_width / 2 - (real_wing_end_width * stud_spacing / 2))
                                :
                                (overall_width - (real_wing_end_width * stud_spacing))
                            )]
                        ]
                        );
                    }
                    if (wing_type == "full" || wing_type == "left")  {
                        translate([0, 0, -0.5]) linear_extrude(block_height * real_height + stud_height + 1) polygon(points=[
                            [stud_spacing * (real_wing_base_length-1), overall_width + 0.01],
                            [overall_length + 0.01, overall_width + 0.01],
                            [overall_length + 0.01, (wing_type == "full" ? overall_width / 2 : 0) + (real_wing_end_width * stud_spacing / (wing_type == "full" ? 2 : 1))]
                        ]
                        );


                    }
                }
                else if (type == "slope") {
                    translate([0, overall_width+0.5, 0]) rotate([90, 0, 0]) linear_extrude(overall_width+1) polygon(points=[
                        [-0.1, (block_height * real_slope_end_height) + stud_height],
                        [min(overall_length, overall_length - (stud_spacing * real_slope_stud_rows) + (wall_play/2)), real_height * block_height - roof_thickness],
                        [min(overall_length, overall_length - (stud_spacing * real_slope_stud_rows) + (wall_play/2)), real_height * block_height + stud_height + 1],
                        [-0.1, real_height * block_height + stud_height + 1]
                    ]);
                }
                else if (type == "curve") {
                    if (real_curve_type == "convex") {
                        difference() {
                            translate([
                                    -curve_circle_length() / 2, // Align the center of the cube with the end of the block.
                                    -0.5, // Center the extra width on the block.
                                    (real_height * block_height) - (curve_circle_height() / 2)  // Align the bottom of the cube with the center of the curve circle.
                                ])
                                cube([curve_circle_length(), overall_width + 1, curve_circle_height()]);

                            translate([
                                    curve_circle_length() / 2,  // Align the end of the curve with the end of the block.
                                    overall_width / 2, // Center it on the block.
                                    (real_height * block_height) - (curve_circle_height() / 2)  // Align the top of the curve with the top of the block.
                                ])
                                rotate([90, 0, 0]) // Rotate sideways
                                translate([0, 0, -overall_width/2]) // Move so the cylinder is z-centered.
                                resize([curve_circle_length(), curve_circle_height(), 0]) // Resize to the approprate scale.
                                cylinder(r=real_height * block_height, h=overall_width);
                        }
                    }
                    else if (real_curve_type == "concave") {
                        union() {
                            translate([0, 0, real_height * block_height]) cube([overall_length - (real_curve_stud_rows * stud_spacing), overall_width, stud_height + .1]);
                            translate([0, 0, block_height * real_height])
                                translate([0, (overall_width+1)/2-.5, 0]) // Center across the end of the block.
                                rotate([90, 0, 0])
                                translate([0, 0, -((overall_width+1)/2)]) // z-center
                                resize([curve_circle_length(), curve_circle_height(), 0]) // Resize to the final dimensions.
                                cylinder(r=block_height * real_height, h=overall_width+1);
                        }
                    }
                }
                else if (type == "baseplate") {
                    // Rounded corners.
                    union() {
                        translate([overall_length, overall_width, 0])                                      translate([-((stud_spacing / 2) - wall_play), -((stud_spacing / 2) - wall_play), 0])                     negative_rounded_corner(r=((stud_spacing / 2) - wall_play), h=real_height * block_height + stud_height);
                        translate([0, overall_width, 0])                                                   translate([((stud_spacing / 2) - wall_play), -((stud_spacing / 2) - wall_play), 0])  rotate([0, 0, 90])  negative_rounded_corner(r=((stud_spacing / 2) - wall_play), h=real_height * block_height + stud_height);
                        translate([((stud_spacing / 2) - wall_play), ((stud_spacing / 2) - wall_play), 0])                                                                                      rotate([0, 0, 180]) negative_rounded_corner(r=((stud_spacing / 2) - wall_play), h=real_height * block_height + stud_height);
                        translate([overall_length, 0, 0])                                                  translate([-((stud_spacing / 2) - wall_play), ((stud_spacing / 2) - wall_play), 0])  rotate([0, 0, 270]) negative_rounded_corner(r=((stud_spacing / 2) - wall_play), h=real_height * block_height + stud_height);
                    }
                }
                else if (type == "round" || type == "round-tile") {
                    // Rounded corners.
                    translate( [ 0, 0, 0 ] ) {
                        translate([overall_length, overall_width, 0]) translate([-((round_distance)), -((round_distance)), 0])                     negative_rounded_corner(r=((round_distance)), h=real_height * block_height + stud_height);
                        translate([0, overall_width, 0])              translate([ ((round_distance)), -((round_distance)), 0]) rotate([0, 0, 90 ]) negative_rounded_corner(r=((round_distance)), h=real_height * block_height + stud_height);
                                                                      translate([ ((round_distance)),  ((round_distance)), 0]) rotate([0, 0, 180]) negative_rounded_corner(r=((round_distance)), h=real_height * block_height + stud_height);
                        translate([overall_length, 0, 0])             translate([-((round_distance)),  ((round_distance)), 0]) rotate([0, 0, 270]) negative_rounded_corner(r=((round_distance)), h=real_height * block_height + stud_height);
                    }
                }

                if (real_horizontal_axle_holes) {
                    // The holes for the horizontal axles.
                    // 1-length bricks have the hole underneath the stud.
                    // >1-length bricks have the holes between the studs.
                    for (height_index = [0 : horizontal_hole_layers - 1]) {
                        translate([horizontal_holes_x_offset(), 0, height_index * horizontal_hole_layer_height])
                        translate([(overall_length - total_studs_length)/2, 0, 0]) {
                            for (axle_hole_index=[horizontal_hole_start_index() : horizontal_hole_end_index()]) {
                                if (!skip_this_horizontal_hole(axle_hole_index, height_index)) {
                                    union() {
                                        translate([axle_hole_index*stud_spacing,overall_width,horizontal_hole_z_offset]) rotate([90, 0, 0])  axle_hole(horizontal_axle_hole_shape, overall_width + block_height);

                                        // Bevels. The +/- 0.1 measurements are here just for nicer previews in OpenSCAD, and could be removed.
                                        if (horizontal_axle_hole_shape == "round") {
                                            translate([axle_hole_index*stud_spacing,horizontal_hole_bevel_depth-0.1,horizontal_hole_z_offset]) rotate([90, 0, 0]) cylinder(r=horizontal_hole_bevel_diameter/2, h=horizontal_hole_bevel_depth+0.1);
                                            translate([axle_hole_index*stud_spacing,overall_width+0.1,horizontal_hole_z_offset]) rotate([90, 0, 0]) cylinder(r=horizontal_hole_bevel_diameter/2, h=horizontal_hole_bevel_depth+0.1);
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }


            /**
             * Any final union()s for the brick.
             */

            if (type == "wing") {
                wing_wall_x_start = stud_spacing * (real_wing_base_length-1);
                right_wall_y_end = (wing_type == "full" ?
                    ((overall_width / 2) - (real_wing_end_width * stud_spacing / 2))
                    :
                    (overall_width - (real_wing_end_width * stud_spacing))
                );
                left_wall_y_end = (wing_type == "full" ? overall_width / 2 : 0) + (real_wing_end_width * stud_spacing / (wing_type == "full" ? 2 : 1));

                // The wing walls are slanted, so offsetting the wall line by a plain wall_thickness in y
                // would leave the wall thinner than wall_thickness perpendicular to its face; stretch the
                // y offset by the slant to make the perpendicular thickness come out to wall_thickness.
                right_wall_y_thickness = wall_thickness * sqrt((overall_length - wing_wall_x_start) ^ 2 + right_wall_y_end ^ 2) / (overall_length - wing_wall_x_start);
                left_wall_y_thickness = wall_thickness * sqrt((overall_length - wing_wall_x_start) ^ 2 + (overall_width - left_wall_y_end) ^ 2) / (overall_length - wing_wall_x_start);

                difference() {
                    union() {
                        if ( wing_type == "full" || wing_type == "right" ){
                            linear_extrude(block_height * real_height) polygon(points=[
                                [wing_wall_x_start, 0],
                                [overall_length, right_wall_y_end],
                                [overall_length, right_wall_y_end + right_wall_y_thickness],
                                [wing_wall_x_start, right_wall_y_thickness]
                            ]);
                        }

                        if (wing_type == "full" || wing_type == "left") {
                            linear_extrude(block_height * real_height) polygon(points=[
                                [wing_wall_x_start, overall_width],
                                [overall_length, left_wall_y_end],
                                [overall_length, left_wall_y_end - left_wall_y_thickness],
                                [wing_wall_x_start, overall_width - left_wall_y_thickness]
                            ]);
                        }
                    }

                    if (real_stud_notches) {subtract_stud_notches();}
                }
            }
            else if (type == "slope") {
                slope_face_x_end = min(overall_length, overall_length - (stud_spacing * real_slope_stud_rows) + (wall_play/2));
                slope_face_z_start = (block_height * real_slope_end_height) + stud_height;
                slope_face_z_end = real_height * block_height;

                // The outer (visible) surface of the slope face goes from
                // (0, z_start + roof_thickness) to (slope_x, z_end).
                slope_outer_z_start = slope_face_z_start + roof_thickness;
                slope_rise = slope_face_z_end - slope_outer_z_start;
                slope_angle = atan2(slope_rise, slope_face_x_end);
                slope_surface_length = sqrt(slope_face_x_end * slope_face_x_end + slope_rise * slope_rise);

                // Fit as many studs as possible along the slope surface at stud_spacing intervals,
                // ensuring at least stud_spacing/2 margin between each end stud and the slope edge.
                max_slope_studs = floor((slope_surface_length - stud_diameter * stud_rescale) / stud_spacing) + 1;
                n_slope_studs = ((slope_surface_length - (max_slope_studs - 1) * stud_spacing) / 2 < stud_spacing / 2)
                    ? max_slope_studs - 1
                    : max_slope_studs;
                slope_stud_span = (n_slope_studs - 1) * stud_spacing;
                first_stud_slope_dist = (slope_surface_length - slope_stud_span) / 2;

                // The roof must be roof_thickness thick perpendicular to the sloped face; a plain
                // vertical offset would leave it thinner by cos(slope angle), approaching zero for
                // steep slopes. The roof's outer face is unchanged; it is thickened downward.
                slope_roof_z_thickness = roof_thickness * slope_surface_length / slope_face_x_end;

                // Continue the roof's underside past the end of the sloped face until it rises to
                // meet the flat roof's underside, rather than stopping in an abrupt vertical step.
                slope_roof_x_meet = slope_face_x_end + ((slope_roof_z_thickness - roof_thickness) * slope_face_x_end / slope_rise);

                // The roof and the slope-surface studs are built in one union so that
                // "open" stud holes can be subtracted through the roof into the cavity.
                difference() {
                    union() {
                        // Clipped to the brick's volume so the thickened underside can't poke below the base.
                        intersection() {
                            cube([overall_length, overall_width, real_height * block_height]);

                            translate([0, overall_width, 0]) rotate([90, 0, 0]) linear_extrude(overall_width) polygon(points=[
                                [0, slope_face_z_start + roof_thickness - slope_roof_z_thickness],
                                [0, slope_face_z_start + roof_thickness],
                                [slope_face_x_end, slope_face_z_end],
                                [slope_roof_x_meet, slope_face_z_end],
                                [slope_roof_x_meet, slope_face_z_end - roof_thickness]
                            ]);
                        }

                        // Studs on the slope surface.
                        if (slope_studs && !real_dual_bottom) {
                            translate([0, stud_diameter * stud_rescale / 2 + (overall_width - total_studs_width) / 2, 0]) {
                                for (ycount=[0:real_width-1]) {
                                    for (i=[0:n_slope_studs - 1]) {
                                        slope_dist = first_stud_slope_dist + i * stud_spacing;
                                        stud_slope_x = slope_dist * cos(slope_angle);
                                        stud_slope_z = slope_outer_z_start + slope_dist * sin(slope_angle);

                                        translate([stud_slope_x, ycount * stud_spacing, stud_slope_z])
                                        rotate([0, -slope_angle, 0])
                                        stud();
                                    }
                                }
                            }
                        }
                    }

                    // Hollow or open stud holes.
                    if (slope_studs && !real_dual_bottom && (stud_type == "hollow" || stud_type == "open")) {
                        translate([0, stud_diameter * stud_rescale / 2 + (overall_width - total_studs_width) / 2, 0]) {
                            for (ycount=[0:real_width-1]) {
                                for (i=[0:n_slope_studs - 1]) {
                                    slope_dist = first_stud_slope_dist + i * stud_spacing;
                                    stud_slope_x = slope_dist * cos(slope_angle);
                                    stud_slope_z = slope_outer_z_start + slope_dist * sin(slope_angle);

                                    translate([stud_slope_x, ycount * stud_spacing, stud_slope_z])
                                    rotate([0, -slope_angle, 0]) {
                                        if (stud_type == "hollow") {
                                            cylinder(r = (hollow_stud_inner_diameter * stud_rescale) / 2, h = stud_height + overlap_for_clean_previews);
                                        } else if (stud_type == "open") {
                                            translate([0, 0, -roof_thickness - overlap_for_clean_previews]) {
                                                cylinder(r = (hollow_stud_inner_diameter * stud_rescale) / 2, h = stud_height + roof_thickness + (2 * overlap_for_clean_previews));
                                            }
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
            else if (type == "curve") {
                // Build the curved face.

                if (real_curve_type == "convex") {
                    intersection() {
                        translate([
                                -curve_circle_length() / 2, // Align the center of the cube with the end of the block.
                                -0.5, // Center the extra width on the block.
                                (real_height * block_height) - (curve_circle_height() / 2)  // Align the bottom of the cube with the center of the curve circle.
                            ])
                            cube([curve_circle_length(), overall_width + 1, curve_circle_height()]);

                        translate([
                                curve_circle_length() / 2,  // Align the end of the curve with the end of the block.
                                overall_width / 2, // Center it on the block.
                                (real_height * block_height) - (curve_circle_height() / 2)  // Align the top of the curve with the top of the block.
                            ])
                            rotate([90, 0, 0]) // Rotate sideways
                            translate([0, 0, -overall_width/2]) // Move so the extrusion is z-centered.
                            linear_extrude(overall_width)
                            difference() {
                                // The visible outer curve.
                                scale([curve_circle_length() / (2 * real_height * block_height), curve_circle_height() / (2 * real_height * block_height)]) circle(r=real_height * block_height);

                                // The hidden inner face is inset with a true offset so that the shell is
                                // wall_thickness thick everywhere; resizing the ellipse instead would leave
                                // it thinner between its two axes.
                                offset(r = -wall_thickness) scale([curve_circle_length() / (2 * real_height * block_height), curve_circle_height() / (2 * real_height * block_height)]) circle(r=real_height * block_height);
                            }
                    }
                }
                else if (real_curve_type == "concave") {
                    intersection() {
                        translate([
                            0,
                            0,
                            (real_height * block_height) - (curve_circle_height() / 2) - wall_thickness // Align the top of the cube with the top of the block.
                        ])
                            cube([curve_circle_length() / 2 + wall_thickness, overall_width, curve_circle_height() / 2 + wall_thickness]);

                       translate([0, 0, block_height * real_height])
                            translate([0, overall_width/2, 0]) // Center across the end of the block.
                            rotate([90, 0, 0])
                            translate([0, 0, -overall_width/2]) // z-center
                            difference() {
                                // The hidden outer face is outset from the visible scoop with a true offset
                                // so that the shell is wall_thickness thick everywhere; resizing the ellipse
                                // instead would leave it thinner between its two axes.
                                linear_extrude(overall_width)
                                    offset(r = wall_thickness)
                                    scale([curve_circle_length() / (2 * block_height * real_height), curve_circle_height() / (2 * block_height * real_height)]) circle(r=block_height * real_height);

                                translate([0, 0, -0.5]) // The inner shape is just a little taller, for nicer OpenSCAD previews.
                                    linear_extrude(overall_width + 1)
                                    scale([curve_circle_length() / (2 * block_height * real_height), curve_circle_height() / (2 * block_height * real_height)]) circle(r=block_height * real_height);
                            }
                    }
                }
            }
            else if (type == "round" || type == "round-tile") {
                difference() {
                    if ( width == 1 && length == 1 ) {
                        translate([overall_length / 2, overall_width / 2, 0]) difference() {
                            cylinder( d = stud_diameter + ( 2 * stud_play ) + ( wall_thickness * 2 ), h = block_height * height );
                            cylinder( d = stud_diameter + ( 2 * stud_play ), h = 100 );
                        }
                    } else {
                        union() {
                            translate([round_distance,                    round_distance,                 0])             rounded_corner_wall(real_rounding);
                            translate([overall_length - (round_distance), round_distance,                 0]) rotate(90)  rounded_corner_wall(real_rounding);
                            translate([overall_length - (round_distance), overall_width - round_distance, 0]) rotate(180) rounded_corner_wall(real_rounding);
                            translate([round_distance,                    overall_width - round_distance, 0]) rotate(270) rounded_corner_wall(real_rounding);
                        }
                    }

                    if (real_stud_notches) {
                        subtract_stud_notches();
                    }

                    if (bottom_gap_height > 0 && bottom_gap_width > 0) {
                        // Subtract the gap around the bottom edge.
                        difference() {
                            union() {
                                translate([round_distance,                    round_distance,                 0])             rounded_corner_wall(real_rounding, height=bottom_gap_height);
                                translate([overall_length - (round_distance), round_distance,                 0]) rotate(90)  rounded_corner_wall(real_rounding, height=bottom_gap_height);
                                translate([overall_length - (round_distance), overall_width - round_distance, 0]) rotate(180) rounded_corner_wall(real_rounding, height=bottom_gap_height);
                                translate([round_distance,                    overall_width - round_distance, 0]) rotate(270) rounded_corner_wall(real_rounding, height=bottom_gap_height);
                            }

                            translate([bottom_gap_width,bottom_gap_width,0]) resize([overall_length - ( bottom_gap_width * 2 ), overall_width - ( bottom_gap_width * 2 ) ,0]) union() {
                                translate([round_distance,                    round_distance,                 0])             rounded_corner_wall(real_rounding, height=bottom_gap_height);
                                translate([overall_length - (round_distance), round_distance,                 0]) rotate(90)  rounded_corner_wall(real_rounding, height=bottom_gap_height);
                                translate([overall_length - (round_distance), overall_width - round_distance, 0]) rotate(180) rounded_corner_wall(real_rounding, height=bottom_gap_height);
                                translate([round_distance,                    overall_width - round_distance, 0]) rotate(270) rounded_corner_wall(real_rounding, height=bottom_gap_height);
                            }
                        }
                    }
                }
            }

            if (real_dual_sided) {
                // Note: any new block() parameter that affects the mirrored half must be forwarded here (and in the dual_bottom call below), or the two halves will disagree.
                translate([overall_length/2, overall_width/2, block_height * height]) mirror([0,0,1]) block(
                    width=real_width,
                    length=real_length,
                    height=real_height,
                    type=type,
                    brand=brand,
                    stud_type=stud_type,
                    block_bottom_type=block_bottom_type,
                    include_wall_splines=include_wall_splines,
                    // wall_splines_rescale is deliberately not forwarded: like the posts, the mirrored half's splines are buried inside the solid body, so their length doesn't matter.
                    horizontal_holes=real_horizontal_axle_holes,
                    horizontal_axle_holes=real_horizontal_axle_holes,
                    horizontal_axle_hole_shape=horizontal_axle_hole_shape,
                    vertical_axle_holes=real_vertical_axle_holes,
                    vertical_axle_hole_shape=vertical_axle_hole_shape,
                    reinforcement=real_reinforcement,
                    wing_type=wing_type,
                    wing_end_width=real_wing_end_width,
                    wing_base_length=real_wing_base_length-1,
                    stud_notches=real_stud_notches,
                    slope_stud_rows=real_slope_stud_rows,
                    slope_end_height=real_slope_end_height,
                    curve_stud_rows=real_curve_stud_rows,
                    curve_type=real_curve_type,
                    curve_end_height=real_curve_end_height,
                    roadway_width=real_roadway_width,
                    roadway_length=real_roadway_length,
                    roadway_x=real_roadway_x,
                    roadway_y=real_roadway_y,
                    roadway_invert=roadway_invert,
                    round_radius=round_radius,
                    stud_rescale=stud_rescale,
                    stud_top_roundness=stud_top_roundness,
                    dual_sided=false,
                    with_posts=false, // The mirrored half's interior is buried inside the solid body, so its posts would be invisible geometry.
                    stud_matrix_string=stud_matrix_string,
                    stud_matrix_columns=stud_matrix_columns,
                    stud_matrix_invert=stud_matrix_invert,
                    stud_matrix_swapxy=stud_matrix_swapxy,
                    scale=scale
                );
            }

            if (real_dual_bottom) {
                // Note: any new block() parameter that affects the mirrored half must be forwarded here (and in the dual_sided call above), or the two halves will disagree.
                translate([overall_length/2, overall_width/2, block_height * height * 2]) mirror([0,0,1]) block(
                    width=real_width,
                    length=real_length,
                    height=real_height,
                    type=type,
                    brand=brand,
                    stud_type=stud_type,
                    block_bottom_type=block_bottom_type,
                    include_wall_splines=include_wall_splines,
                    wall_splines_rescale=wall_splines_rescale,
                    horizontal_holes=real_horizontal_axle_holes,
                    horizontal_axle_holes=real_horizontal_axle_holes,
                    horizontal_axle_hole_shape=horizontal_axle_hole_shape,
                    vertical_axle_holes=real_vertical_axle_holes,
                    vertical_axle_hole_shape=vertical_axle_hole_shape,
                    reinforcement=real_reinforcement,
                    wing_type=wing_type,
                    wing_end_width=real_wing_end_width,
                    wing_base_length=real_wing_base_length,
                    stud_notches=real_stud_notches,
                    stud_matrix_string="_", // To disable studs on the upside-down piece.
                    slope_stud_rows=real_slope_stud_rows,
                    slope_end_height=real_slope_end_height,
                    curve_stud_rows=real_curve_stud_rows,
                    curve_type=real_curve_type,
                    curve_end_height=real_curve_end_height,
                    roadway_width=real_roadway_width,
                    roadway_length=real_roadway_length,
                    roadway_x=real_roadway_x,
                    roadway_y=real_roadway_y,
                    round_radius=round_radius,
                    stud_rescale=stud_rescale,
                    stud_top_roundness=stud_top_roundness,
                    dual_sided=false,
                    dual_bottom=false,
                    with_posts=with_posts,
                    scale=scale
                );
            }
    }

    module post(vertical_axle_hole) {
        difference() {
            translate( [ 0, 0, post_offset ] ) {
                cylinder(r=post_diameter/2, h=real_height*block_height-post_offset);
            }

            if (vertical_axle_hole==true) {
                translate([0,0,-block_height/2])
                    axle_hole(vertical_axle_hole_shape, (real_height+1)*block_height);
            } else {
                translate([0,0,-0.5]) cylinder(r=(post_diameter/2)-post_wall_thickness, h=real_height*block_height+1);
            }
        }
    }

    module reinforcement() {
        union() {
            translate([0,0,real_height*block_height/2]) union() {
                cube([reinforcing_width, 2 * (stud_spacing - (2 * wall_play)), real_height * block_height],center=true);
                rotate(v=[0,0,1],a=90) cube([reinforcing_width, 2 * (stud_spacing - (2 * wall_play)), real_height * block_height], center=true);
            }
        }
    }

    module axle_hole(shape, depth) {
        if (shape == "cross") {
            translate([0,0,depth/2]) union() {
                cube([axle_diameter,axle_spline_width,depth],center=true);
                cube([axle_spline_width,axle_diameter,depth],center=true);
            }
        } else {
            cylinder(r=horizontal_hole_diameter/2, h=depth);
        }
    }

    module stud() {
        // The top-cap height and rounding are scaled so that stud proportions are the same at every scale.
        stud_top_height=1 * scale;
        stud_body_height=(stud_top_roundness != 0) ? (stud_height - stud_top_height) : stud_height;
        difference() {
            union() {
                cylinder(r=(stud_diameter*stud_rescale)/2,h=stud_body_height);

                if (stud_top_roundness != 0) {
                    translate([0,0,stud_body_height])
                    rounded_stud_top(height=stud_top_height, radius=(stud_diameter*stud_rescale)/2,curve_height=stud_top_roundness * scale);
                }
            }
        }
    }

    module rounded_stud_top(
        height,
        radius,
        curve_height
        ) {
        // Clamp the rounding to what the geometry supports (it must stay under half the
        // radius, and within the cap height) instead of aborting the whole render:
        // extreme stud_rescale values can shrink the radius below what the
        // stud_top_roundness setting asks for.
        real_curve_height=min(curve_height, (radius/2) - (0.01 * scale), height);
        base_height=height-real_curve_height;
        union() {
            cylinder(h=base_height, r=radius);
            translate([0,0,base_height])
            difference() {
                union() {
                    rotate_extrude()
                    hull() {
                        translate([radius-real_curve_height, 0, 0])
                        circle(real_curve_height);
                    };
                    cylinder(h=real_curve_height, r=(radius-real_curve_height));
                }
                translate([0,0,-real_curve_height])
                cylinder(h=real_curve_height, r=(radius));
            }

        };
    }

    module subtract_stud_notches() {
        translate([overall_length/2, overall_width/2, -.001])
            translate([0, 0, -(1/3 * block_height)]) block(
                width=real_width,
                length=real_length,
                height=1/3,
                brand=brand,
                stud_type="solid",
                block_bottom_type=block_bottom_type,
                include_wall_splines=include_wall_splines,
                type="brick",
                stud_rescale=1.1,
                stud_top_roundness=stud_top_roundness,
                scale=scale
            );
    }

    module rounded_corner_wall(radius, height=real_height * block_height) {
        difference() {
            rotate([0,0,180]) {
                rotate_extrude(angle=90) {
                    square([radius * stud_spacing - wall_play, height]);
                }
            }
            translate([0,0,-overlap_for_clean_previews])
            rotate([0,0,179]) {
                // just a little wider to avoid false surfaces
                rotate_extrude(angle=92) {
                    square([(radius * stud_spacing) - wall_thickness - wall_play, height + ( 2 * overlap_for_clean_previews )]);
                }
            }
        }
    }

    function curve_circle_length() = (overall_length - (stud_spacing * min(real_length - 1, real_curve_stud_rows)) + (wall_play/2)) * 2;
    function curve_circle_height() = (
            (
                (block_height * real_height) - (real_curve_end_height * block_height)) * 2) - (real_curve_type == "concave" ? (stud_height * 2) + (wall_thickness * 2) : 0);

    function wing_width(x_pos) = (real_width - width_loss(x_pos));

    function width_loss(x_pos) = (type != "wing" ? 0 :
        round((wing_type == "full" ?
            max(0, (2 * wing_slope * (x_pos - (real_wing_base_length - 1)))) + 0.3 // Full wing
            :
            max(0, (wing_slope * (x_pos - (real_wing_base_length - 1)))) + 0.2 // Half wing
        )) // +extra is because full studs can still fit on partially missing bases, but not by much
    );

    function horizontal_hole_start_index() = (
        (
            (type == "slope" && real_slope_stud_rows == 1)
            || (type == "curve" && real_curve_stud_rows == 1)
        )
        ?
        real_length - 1
        :
        0
    );
    function horizontal_hole_end_index() = (
        (
            real_length == 1
            || (type == "slope" && real_slope_stud_rows == 1)
            || (type == "curve" && real_curve_stud_rows == 1)
        )
        ?
        real_length - 1
        :
        real_length - 2
    );
    function skip_this_horizontal_hole(xcount, zcount) = (
        (type == "slope" && ((zcount >= slope_end_height) && (xcount <= real_length - real_slope_stud_rows - 1)))
        ||
        (type == "curve" && ((zcount >= curve_end_height) && (xcount <= real_length - real_curve_stud_rows - 1)))
    );

    function horizontal_holes_x_offset() = (
        (horizontal_hole_diameter / 2)
        + (
            (
                real_length == 1
                || (type == "slope" && real_slope_stud_rows == 1)
                || (type == "curve" && real_curve_stud_rows == 1)
            )
            ?
            0
            :
            (stud_spacing / 2)
        )
    );

    function skip_this_vertical_axle_hole(xcount, ycount) = (
        (type == "slope" && xcount < (real_length - real_slope_stud_rows + 1))
        ||
        (type == "curve" && xcount < (real_length - real_curve_stud_rows + 1))

    );

    // Ranges are zeron indexed
    function skip_this_stud(xcount, ycount) = (
        (type == "wing" && (
            (wing_type == "full" && ((ycount+1 <= ceil(width_loss(xcount+1)/2)) || (ycount+1 > floor(real_width - (width_loss(xcount+1)/2)))))
            || (wing_type == "left" && ycount+1 > wing_width(xcount+1))
            || (wing_type == "right" && ycount < width_loss(xcount+1))
            )
        )
        ||
        ( real_stud_matrix_string != "" && stud_matrix_invert && pos_in_stud_matrix(xcount, ycount))
        ||
        ( real_stud_matrix_string != "" && ! stud_matrix_invert && !pos_in_stud_matrix(xcount, ycount))
        ||
        ( ! roadway_invert && real_roadway_width > 0 && real_roadway_length > 0 && pos_in_roadway(xcount, ycount))
        ||
        ( roadway_invert && real_roadway_width > 0 && real_roadway_length > 0 && !pos_in_roadway(xcount, ycount))
        ||
        (type == "round" && (
            stud_clipped_by_corner(xcount, ycount, round_distance,                  round_distance,                 -1, -1)
            || stud_clipped_by_corner(xcount, ycount, overall_length - round_distance, round_distance,                  1, -1)
            || stud_clipped_by_corner(xcount, ycount, overall_length - round_distance, overall_width - round_distance,  1,  1)
            || stud_clipped_by_corner(xcount, ycount, round_distance,                  overall_width - round_distance, -1,  1)
        ))
    );

    // A stud must be omitted if its footprint reaches into a corner's rounding-cut
    // region and extends beyond that corner's rounding circle. The cut region is the
    // box between the brick's corner and the corner circle's center at (ccx, ccy);
    // (dirx, diry) point from that center toward the brick's corner (-1 = min side,
    // 1 = max side). The direction can't be derived from (ccx, ccy): on a fully
    // round brick all four circle centers coincide at the center of the brick.
    function stud_clipped_by_corner(xcount, ycount, ccx, ccy, dirx, diry) =
        let (
            stud_r = (stud_diameter * stud_rescale) / 2,
            sx = ((overall_length - total_studs_length) / 2) + stud_r + (xcount * stud_spacing),
            sy = ((overall_width - total_studs_width) / 2) + stud_r + (ycount * stud_spacing),
            in_corner_x = (dirx < 0) ? (sx - stud_r < ccx) : (sx + stud_r > ccx),
            in_corner_y = (diry < 0) ? (sy - stud_r < ccy) : (sy + stud_r > ccy)
        )
        in_corner_x && in_corner_y
        && sqrt((sx - ccx) ^ 2 + (sy - ccy) ^ 2) + stud_r > round_distance;

    function pos_in_roadway(x, y) = (
        x >= real_roadway_x
        && y >= real_roadway_y
        && y < real_roadway_y + real_roadway_width
        && x < real_roadway_x + real_roadway_length
    );

    function pos_in_stud_matrix(x, y) = (
      (stud_matrix_swapxy && pos_in_stud_matrix_swappable(y,x))
      ||
      (!stud_matrix_swapxy && pos_in_stud_matrix_swappable(x,y))
    );

    function pos_in_stud_matrix_swappable(x, y) = (
      real_stud_matrix_string != "" && x<stud_matrix_columns &&
      "*" == real_stud_matrix_string[y*stud_matrix_columns + x]
    );

    module negative_rounded_corner(r,h) {
        difference() {
            translate([0, 0, -overlap_for_clean_previews]) cube([r+(2*overlap_for_clean_previews), r+(2*overlap_for_clean_previews), h+(2*overlap_for_clean_previews)]);
            translate([0, 0, -overlap_for_clean_previews]) cylinder(r=r, h=h + (2 * overlap_for_clean_previews ));
        }
    }

    function char_replace( s, find, replace ) = ( len(s) == 0 ? s : ( chr( [ for ( i = [ 0 : len(s) - 1 ] ) s[i] == find ? ord( replace ) : ord( s[i] ) ] ) ) );
}

module uncenter(
    width,
    length,
    height,
    stud_spacing=8,
    x_wall_play=0.1,
    y_wall_play=0.1,
    z_wall_play=0.1
    ) {
    translate([((stud_spacing * length) / 2) - x_wall_play, ((stud_spacing * width) / 2) - y_wall_play, height ? ((stud_spacing * height) / 2) - z_wall_play : 0]) children();
}

module place(x, y, z=0) {
    translate([8 * y, 8 * x, z * 9.6]) children();
}

module stack(x=0,y=0,z=0) {
    union() {
        place(x,y,z) {
            children();
        }
    }
}

function compute_real_height(type, height) = max((type == "baseplate" ? 1 : 1/3), height);

function compute_block_height(type, brand) = (
    type == "baseplate"
        ? (brand == "lego" ? 1.3 : 1.3 * 2)
        : (brand == "lego" ? 9.6 : 9.6 * 2)
);

function block_height(height_ratio=1, brand="lego", type="block") =
  let (
    real_height = compute_real_height(type, height_ratio),
    block_height = compute_block_height(type, brand)
  )
  (real_height * block_height);

