//! The catalogue's validation: the one range check of every user value, its message, and
//! the ranges derived from the physics (h0's cap from the neighbour list).

use cempack_engine::catalogue::{self, MAX_H0_D};
use cempack_engine::pack::neighbors::DEFAULT_CAP;

#[test]
fn the_bonding_range_cap_is_half_the_neighbour_cap_in_diameters() {
    // The neighbour list keeps gaps up to 0.4 R; a gap h in R is h/2 in d.
    assert_eq!(DEFAULT_CAP, 0.4);
    assert!((MAX_H0_D - 0.2).abs() < 1e-15, "{MAX_H0_D}");
    assert!(catalogue::check("h0", 0.2).is_ok());
    let e = catalogue::check("h0", 0.21).unwrap_err().to_string();
    assert_eq!(e, "invalid parameter h0 = 0.21: must lie in [0, 0.2] (d)");
}

#[test]
fn bounds_in_messages_are_written_plainly_or_in_e_notation_by_size() {
    // A small bound is written 1e-10, not 0.0000000001; an ordinary one as it is.
    let e = catalogue::check("tol", 1.0).unwrap_err().to_string();
    assert_eq!(e, "invalid parameter tol = 1: must lie in [1e-10, 1)");
    let e = catalogue::check("alpha", 0.0).unwrap_err().to_string();
    assert!(e.ends_with("must lie in (0, 1]"), "{e}");
    // A zero bound stays 0 (not 0e0), with the unit after it.
    let e = catalogue::check("cement-g", 0.0).unwrap_err().to_string();
    assert!(e.ends_with("must be > 0 Pa"), "{e}");
    let e = catalogue::check("cement-nu", 0.5).unwrap_err().to_string();
    assert!(e.ends_with("must lie in (-1, 0.5)"), "{e}");
}

#[test]
fn every_entry_is_listed_once_and_found_by_its_id() {
    let ids: Vec<&str> = catalogue::entries().map(|e| e.id).collect();
    assert!(ids.len() > 40, "{} entries", ids.len());
    for id in [
        "alpha",
        "h0",
        "tol",
        "bulk_pa",
        "shear_pa",
        "z_star",
        "saturation",
    ] {
        assert!(ids.contains(&id), "{id} missing from entries()");
    }
    let mut unique = ids.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), ids.len(), "an id is listed twice");
    for id in &ids {
        assert_eq!(catalogue::entry(id).map(|e| e.id), Some(*id));
    }
}
