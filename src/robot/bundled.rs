//! The sample robots shipped inside the library (the defaults of the CLI and the page).

/// (id, display name, URDF text); the PUMA 560 first.
pub const ROBOTS: &[(&str, &str, &str)] = &[
    (
        "puma560",
        "PUMA 560 (modified DH)",
        include_str!("../../robots/puma560.urdf"),
    ),
    (
        "stanford",
        "Stanford arm",
        include_str!("../../robots/stanford.urdf"),
    ),
    (
        "rx90",
        "Staubli RX-90",
        include_str!("../../robots/rx90.urdf"),
    ),
    (
        "planar2r",
        "Planar 2R arm",
        include_str!("../../robots/planar2r.urdf"),
    ),
];

/// The URDF text of a bundled robot.
pub fn robot(id: &str) -> Option<&'static str> {
    ROBOTS.iter().find(|r| r.0 == id).map(|r| r.2)
}
