//! Hand cases of the checker's exact 2-D test of item 6 (a rectangle against the edge or
//! vertex another face shares with it): closed sets, so touching counts as meeting, on
//! every side and corner of the rectangle [0, 2] x [0, 2], from either end of the segment.

use certify_grasp::check::region::segment_meets_rect;
use certify_grasp::num::Q;
use certify_grasp::proof::types::{Rat, Rect};

fn square() -> Rect {
    let end = |x: i64| Rat(Q::from_int(x));
    Rect {
        a: [end(0), end(2)],
        b: [end(0), end(2)],
    }
}

fn meets(p: (i64, i64), t: (i64, i64)) -> bool {
    let q = Q::from_int;
    segment_meets_rect(&(q(p.0), q(p.1)), &(q(t.0), q(t.1)), &square())
}

#[test]
fn crossing_passing_and_points() {
    // A diagonal passing by the corner (2, 2) at distance: x + y = 5.
    assert!(!meets((5, 0), (0, 5)));
    // Crossing the rectangle.
    assert!(meets((-1, 1), (3, 1)));
    // Beside it, overlapping in a but not in b.
    assert!(!meets((-1, 3), (3, 3)));
    // A point inside and outside.
    assert!(meets((1, 1), (1, 1)));
    assert!(!meets((3, 1), (3, 1)));
}

#[test]
fn segments_touching_the_rectangle_meet_it() {
    // A point of each side and a point outside beyond it, in both directions.
    for (side, outside) in [
        ((2, 1), (3, 1)),
        ((0, 1), (-1, 1)),
        ((1, 2), (1, 3)),
        ((1, 0), (1, -1)),
    ] {
        assert!(meets(side, outside), "{side:?}-{outside:?}");
        assert!(meets(outside, side), "{outside:?}-{side:?}");
        assert!(meets(side, side), "{side:?}");
        assert!(!meets(outside, outside), "{outside:?}");
    }
    assert!(!meets((3, 1), (4, 1)));
    assert!(!meets((1, 3), (1, 4)));
    assert!(!meets((-2, 1), (-1, 1)));
    assert!(!meets((1, -2), (1, -1)));
    // The diagonal x + y = 4 through the corner (2, 2), in both directions (the
    // rectangle's corners are then all on one side or on the line, with either sign of
    // the segment's normal), and x + y = 5 beside it.
    assert!(meets((0, 4), (4, 0)));
    assert!(meets((4, 0), (0, 4)));
    assert!(!meets((0, 5), (5, 0)));
    // The diagonal x - y = 2 through the corner (2, 0), both ways, and x - y = 3 beside it.
    assert!(meets((3, 1), (1, -1)));
    assert!(meets((1, -1), (3, 1)));
    assert!(!meets((4, 1), (2, -1)));
}
