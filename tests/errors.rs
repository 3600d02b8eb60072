//! Refused inputs: every bad URDF of tests/data/bad/ (see its README.md) is an `Err` whose message names the
//! offending element (link, joint, attribute); bad options and bad states are errors, never panics; truncated
//! and byte-flipped URDFs never panic.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use symdyn::{generate, generate_graph, Error, Form, Options, State};

mod common;
use common::Rng;

macro_rules! bad {
    ($name:literal) => {
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/bad/",
            $name,
            ".urdf"
        ))
    };
}

const PUMA: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/puma560.urdf"));
const PLANAR: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/planar2r.urdf"));

/// `generate` refuses `urdf`; the message contains every one of `names` (case-insensitive). Returns the message.
fn refused(file: &str, urdf: &str, names: &[&str]) -> String {
    let err = match generate(urdf, &Options::default()) {
        Ok(_) => panic!("{file}: accepted, expected an error"),
        Err(e) => e,
    };
    let msg = err.to_string();
    let low = msg.to_lowercase();
    for n in names {
        assert!(
            low.contains(&n.to_lowercase()),
            "{file}: message does not name {n}: {msg}"
        );
    }
    msg
}

#[test]
fn malformed_xml_names_the_line() {
    let msg = refused(
        "malformed_xml",
        bad!("malformed_xml"),
        &["malformed", "line", "arm"],
    );
    assert!(
        msg.contains("line 5") || msg.contains("line 8"),
        "malformed_xml: the line of the unclosed <link name=\"arm\"> (5) or of the mismatch (8): {msg}"
    );
}

#[test]
fn duplicate_link_names_the_link() {
    refused(
        "dup_link",
        bad!("dup_link"),
        &["duplicate", "link", "\"arm\""],
    );
}

#[test]
fn duplicate_joint_names_the_joint() {
    refused(
        "dup_joint",
        bad!("dup_joint"),
        &["duplicate", "joint", "\"elbow\""],
    );
}

#[test]
fn two_roots_names_both() {
    refused(
        "two_roots",
        bad!("two_roots"),
        &["root", "\"world\"", "\"island\""],
    );
}

#[test]
fn cycle_names_links_and_joints() {
    refused(
        "cycle",
        bad!("cycle"),
        &[
            "cycle",
            "\"a\"",
            "\"b\"",
            "\"c\"",
            "\"a_to_b\"",
            "\"b_to_c\"",
            "\"c_to_a\"",
        ],
    );
}

#[test]
fn two_parents_names_the_link_and_both_joints() {
    refused(
        "two_parents",
        bad!("two_parents"),
        &["\"b\"", "\"a_to_b\"", "\"base_to_b\""],
    );
}

#[test]
fn missing_parent_names_joint_and_link() {
    refused(
        "missing_parent",
        bad!("missing_parent"),
        &["joint \"elbow\"", "parent", "\"ghost\""],
    );
}

#[test]
fn missing_child_names_joint_and_link() {
    refused(
        "missing_child",
        bad!("missing_child"),
        &["joint \"elbow\"", "child", "\"ghost\""],
    );
}

#[test]
fn nan_number_names_joint_origin_xyz() {
    refused(
        "nan_number",
        bad!("nan_number"),
        &["joint \"shoulder\"", "origin", "xyz", "nan"],
    );
}

#[test]
fn inf_mass_names_link_and_mass() {
    refused(
        "inf_mass",
        bad!("inf_mass"),
        &["link \"arm\"", "mass", "inf"],
    );
}

#[test]
fn bad_number_names_joint_origin_xyz() {
    let msg = refused(
        "bad_number",
        bad!("bad_number"),
        &["shoulder", "origin", "xyz", "abc"],
    );
    // the number is on line 6; line 2 is the comment that quotes it
    assert!(
        !msg.contains("line 2"),
        "bad_number: points at the comment: {msg}"
    );
}

#[test]
fn zero_axis_names_joint_and_axis() {
    refused(
        "zero_axis",
        bad!("zero_axis"),
        &["joint \"shoulder\"", "axis"],
    );
}

#[test]
fn massless_subtree_names_the_joint() {
    refused(
        "massless_subtree",
        bad!("massless_subtree"),
        &["joint \"wrist\"", "mass"],
    );
}

#[test]
fn a_floating_joint_off_the_root_and_planar_joints_are_refused() {
    refused(
        "floating_joint",
        bad!("floating_joint"),
        &[
            "floating joint \"free\"",
            "\"stand\"",
            "not the root link \"world\"",
        ],
    );
    refused(
        "planar_joint",
        bad!("planar_joint"),
        &["joint \"slide\"", "planar", "not supported"],
    );
}

#[test]
fn unknown_joint_type_names_the_joint() {
    let msg = refused(
        "unknown_joint_type",
        bad!("unknown_joint_type"),
        &["joint \"hinge\"", "hinge"],
    );
    assert!(
        msg.contains("unknown") || msg.contains("not supported"),
        "unknown_joint_type: {msg}"
    );
}

#[test]
fn no_links_is_refused() {
    refused("no_links", bad!("no_links"), &["no links"]);
}

#[test]
fn negative_mass_names_link_and_mass() {
    refused(
        "negative_mass",
        bad!("negative_mass"),
        &["link \"arm\"", "mass", "-1"],
    );
}

#[test]
fn gravity_must_be_finite() {
    for g in [
        [f64::NAN, 0.0, 0.0],
        [0.0, f64::INFINITY, 0.0],
        [0.0, 0.0, f64::NEG_INFINITY],
    ] {
        let o = Options {
            gravity: g,
            ..Options::default()
        };
        let msg = match generate(PLANAR, &o) {
            Ok(_) => panic!("gravity {g:?} accepted"),
            Err(e) => e.to_string(),
        };
        assert!(msg.contains("gravity"), "{msg}");
    }
}

#[test]
fn zero_budget_is_an_argument_error() {
    let o = Options {
        max_addends: 0,
        ..Options::default()
    };
    assert!(matches!(generate(PLANAR, &o), Err(Error::Argument(_))));
}

#[test]
fn small_budget_stops_with_a_budget_error() {
    let o = Options {
        max_addends: 20,
        ..Options::default()
    };
    match symdyn::generate_developed(PUMA, &o) {
        Err(Error::Budget { size, budget, .. }) => {
            assert_eq!(budget, 20);
            assert!(size > 20);
        }
        Err(e) => panic!("expected a budget error, got {e}"),
        Ok(_) => panic!("PUMA 560 developed within 20 addends"),
    }
}

/// A star of `n` moving links, each on its own revolute joint from the base.
fn star(n: usize) -> String {
    let mut u = String::from("<robot name=\"star\"><link name=\"base\"/>\n");
    for k in 0..n {
        u += &format!(
            "<link name=\"l{k}\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link><joint name=\"j{k}\" type=\"revolute\"><parent link=\"base\"/><child link=\"l{k}\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
        );
    }
    u + "</robot>\n"
}

/// The body limit of the URDF reader: 4096 moving bodies are read, 4097 are refused by an error that says the
/// size and the limit.
#[test]
fn more_than_4096_bodies_is_too_large() {
    let read = |n: usize| symdyn::robot::urdf::robot_from_urdf(&star(n), [0.0, 0.0, -9.81], true);
    let r = read(4096).expect("4096 bodies are read");
    assert_eq!(r.bodies.len(), 4096);
    match read(4097) {
        Err(
            e @ Error::TooLarge {
                size: 4097,
                limit: 4096,
            },
        ) => {
            let text = e.to_string();
            assert!(
                text.contains("4097") && text.contains("limit 4096"),
                "{text}"
            );
        }
        Err(e) => panic!("expected TooLarge, got {e}"),
        Ok(_) => panic!("4097 bodies were read"),
    }
    match generate(&star(4097), &Options::default()) {
        Err(Error::TooLarge {
            size: 4097,
            limit: 4096,
        }) => {}
        other => panic!("generate: expected TooLarge, got {:?}", other.err()),
    }
}

#[test]
fn huge_input_is_too_large() {
    let limit = 16usize << 20;
    // a valid robot padded with whitespace past 16 MiB: refused by size, not by content
    let mut text = String::with_capacity(limit + PLANAR.len() + 2);
    text.push_str(PLANAR);
    text.push_str(&" ".repeat(limit + 1 - PLANAR.len()));
    assert!(text.len() > limit);
    match generate(&text, &Options::default()) {
        Err(Error::TooLarge { size, limit: l }) => {
            assert_eq!(size, text.len());
            assert_eq!(l, limit);
        }
        Err(e) => panic!("expected TooLarge, got {e}"),
        Ok(_) => panic!("a {} byte input was accepted", text.len()),
    }
    match generate_graph(&text, &Options::default()) {
        Err(Error::TooLarge { .. }) => {}
        other => panic!("generate_graph: expected TooLarge, got {:?}", other.err()),
    }
}

#[test]
fn bad_states_are_errors_not_panics() {
    let model =
        symdyn::generate_developed(PLANAR, &Options::default()).expect("planar 2R generates");
    let reduced = symdyn::reduce(&model, &Default::default()).expect("reduces");
    let ok = State {
        q: vec![0.1, 0.2],
        dq: vec![0.3, 0.4],
        ddq: vec![0.5, 0.6],
    };
    for form in [Form::Graph, Form::Developed, Form::Reduced] {
        assert!(model.eval(&ok, None, form).is_ok());
        assert!(reduced.eval(&ok, None, form).is_ok());
    }
    let mut bad = Vec::new();
    for (field, what) in [(0, "q"), (1, "dq"), (2, "ddq")] {
        for v in [f64::NAN, f64::INFINITY] {
            let mut s = ok.clone();
            [&mut s.q, &mut s.dq, &mut s.ddq][field][1] = v;
            bad.push((format!("{what}[1] = {v}"), s));
        }
        for len in [0, 1, 3] {
            let mut s = ok.clone();
            [&mut s.q, &mut s.dq, &mut s.ddq][field].resize(len, 0.0);
            bad.push((format!("{what} of length {len}"), s));
        }
    }
    for (what, s) in &bad {
        for form in [Form::Graph, Form::Developed, Form::Reduced] {
            for m in [&model, &reduced] {
                match m.eval(s, None, form) {
                    Err(Error::Argument(msg)) => assert!(!msg.is_empty()),
                    Err(e) => panic!("{what} {form:?}: unexpected error kind {e}"),
                    Ok(_) => panic!("{what} {form:?}: accepted"),
                }
            }
        }
        assert!(model.values(s, None).is_err(), "{what}: values accepted");
    }
    // wrong number of parameters
    assert!(model.eval(&ok, Some(&[1.0]), Form::Developed).is_err());
    let sym = symdyn::generate_developed(
        PLANAR,
        &Options {
            symbolic: true,
            ..Options::default()
        },
    )
    .expect("symbolic planar 2R generates");
    let mut p = sym.param_values.clone();
    p.pop();
    assert!(sym.eval(&ok, Some(&p), Form::Developed).is_err());
    assert!(sym.eval(&ok, Some(&p), Form::Graph).is_err());
    p.push(1.0);
    p.push(1.0);
    assert!(sym.eval(&ok, Some(&p), Form::Developed).is_err());
    // a graph-only model has no developed form
    let g = generate_graph(PLANAR, &Options::default()).expect("graph");
    assert!(g.eval(&ok, None, Form::Developed).is_err());
    assert!(g.eval(&ok, None, Form::Graph).is_ok());
}

/// Runs `f`; natively a panic is caught and reported with `what`, in wasm a panic aborts the test anyway.
fn no_panic<T>(what: &str, f: impl FnOnce() -> T) -> T {
    #[cfg(not(target_family = "wasm"))]
    {
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
            Ok(x) => x,
            Err(e) => {
                let m = e
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                panic!("{what}: panicked: {m}")
            }
        }
    }
    #[cfg(target_family = "wasm")]
    {
        let _ = what;
        f()
    }
}

#[test]
fn truncated_urdfs_never_panic() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut accepted = 0;
    for _ in 0..200 {
        let cut = rng.below(PUMA.len());
        if !PUMA.is_char_boundary(cut) {
            continue;
        }
        let text = &PUMA[..cut];
        let r = no_panic(&format!("PUMA 560 cut at byte {cut}"), || {
            generate(text, &Options::default())
        });
        match r {
            Ok(_) => accepted += 1,
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
    // only a cut after the closing </robot> leaves a complete robot
    assert!(accepted <= 2, "{accepted} truncated URDFs accepted");
}

#[test]
fn byte_flipped_urdfs_never_panic() {
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    for (name, text, develop) in [("planar2r", PLANAR, true), ("puma560", PUMA, false)] {
        let bytes = text.as_bytes();
        for _ in 0..200 {
            let mut b = bytes.to_vec();
            for _ in 0..1 + rng.below(3) {
                let at = rng.below(b.len());
                // printable ASCII, so the text stays UTF-8 (the URDFs are ASCII)
                b[at] = b' ' + rng.below(95) as u8;
            }
            let Ok(s) = String::from_utf8(b) else {
                continue;
            };
            let what = format!("{name} with flipped bytes");
            let o = Options {
                max_addends: 20_000,
                ..Options::default()
            };
            no_panic(&what, || {
                let r = if develop {
                    generate(&s, &o)
                } else {
                    generate_graph(&s, &o)
                };
                if let Ok(m) = r {
                    let n = m.dof();
                    let st = State {
                        q: vec![0.3; n],
                        dq: vec![0.2; n],
                        ddq: vec![0.1; n],
                    };
                    let _ = m.eval(&st, None, Form::Graph);
                }
            });
        }
    }
}

#[test]
fn robot_without_moving_joints_is_refused() {
    let urdf = r#"<robot name="statue"><link name="a"/><link name="b"><inertial><mass value="1"/>
        <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
        <joint name="weld" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#;
    let e = generate(urdf, &Options::default())
        .expect_err("no DOF")
        .to_string();
    assert!(e.contains("statue") && e.contains("no moving joint"), "{e}");
}

#[test]
fn every_export_of_every_accepted_fuzzed_urdf_works_or_errs() {
    // byte flips of the planar arm that still generate must also reduce and export without a panic
    let mut rng = Rng(0x5151_2020);
    let bytes = PLANAR.as_bytes();
    let mut exported = 0;
    for _ in 0..60 {
        let mut b = bytes.to_vec();
        let at = rng.below(b.len());
        b[at] = b' ' + (rng.below(95) as u8);
        let Ok(text) = String::from_utf8(b) else {
            continue;
        };
        let Ok(m) = no_panic("generate", || generate(&text, &Options::default())) else {
            continue;
        };
        exported += 1;
        let r = no_panic("reduce", || symdyn::reduce(&m, &Default::default()))
            .expect("a generated model reduces");
        for t in symdyn::Target::ALL {
            let out = no_panic("export", || symdyn::export(&r, t, &Default::default()));
            assert!(out.is_ok(), "{t:?}: {out:?}");
        }
    }
    // most single-byte flips land in numbers, names or whitespace and leave a valid robot
    assert!(
        exported >= 10,
        "only {exported} of 60 fuzzed URDFs were exported"
    );
}

#[test]
fn degree_beyond_what_a_monomial_holds_is_an_error() {
    // 140 links about x all mimicking the first joint: sin q1 and cos q1 reach degrees above 255
    let mut links = String::from(r#"<link name="l0"/>"#);
    let mut joints = String::new();
    for i in 1..=140 {
        links.push_str(&format!(
            r#"<link name="l{i}"><inertial><origin xyz="0 0.1 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>"#
        ));
        let mimic = if i > 1 { r#"<mimic joint="j1"/>"# } else { "" };
        joints.push_str(&format!(
            r#"<joint name="j{i}" type="revolute"><parent link="l{}"/><child link="l{i}"/><origin xyz="0 0.2 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>{mimic}</joint>"#,
            i - 1
        ));
    }
    let urdf = format!(r#"<robot name="coil">{links}{joints}</robot>"#);
    // h_G,1 alone stays small (polynomials in s1, c1), so the degree guard is what stops it, not the budget
    let mut m = generate(&urdf, &Options::default()).expect("the coil generates");
    match m.develop_expression("hG1", &mut |_, _, _| true) {
        Err(e @ Error::Degree { .. }) => {
            assert!(
                e.to_string().contains("hG1") && e.to_string().contains("255"),
                "{e}"
            )
        }
        Err(e) => panic!("expected the degree error, got {e}"),
        Ok(e) => panic!("{} developed past degree 255", e.name),
    }
    assert_eq!(m.not_developed("hG1").map(|u| u.reason), Some("degree"));
}

#[test]
fn near_right_angles_are_reported_and_snapped_on_request() {
    // the PUMA 560 with its right angles written 1.5708 (3.7e-6 off): reported, not snapped by default
    let text = PUMA.replace("1.5707963267948966", "1.5708");
    assert_ne!(text, PUMA);
    let m = generate(&text, &Options::default()).expect("generates");
    let near = &m.robot.near_right_angles;
    assert!(!near.is_empty(), "no near right angle reported");
    assert!(
        near.iter().all(|n| n.distance > 1e-6 && n.distance < 1e-5),
        "{near:?}"
    );
    assert!(near[0].element.contains("joint"), "{near:?}");
    // snapped, it is the bundled PUMA 560: the same model as Corke's exact right angles (Pinocchio's values)
    let snapped = generate(
        &text,
        &Options {
            snap_angles: 1e-4,
            ..Options::default()
        },
    )
    .expect("generates");
    assert!(snapped.robot.near_right_angles.is_empty());
    let (_, fx) = project_fixture!("robots/puma560.urdf", "puma560");
    for (k, st) in fx.states.iter().enumerate() {
        let d = snapped.eval(&st.state(), None, Form::Graph).unwrap();
        common::assert_vec(&format!("snapped PUMA state {k} tau"), &d.tau, &st.tau);
        let u = m.eval(&st.state(), None, Form::Graph).unwrap();
        let off = u
            .tau
            .iter()
            .zip(&st.tau)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        assert!(
            off > 1e-9,
            "the unsnapped model should differ from the exact one (by {off:e})"
        );
    }
    let bad = Options {
        snap_angles: f64::NAN,
        ..Options::default()
    };
    assert!(generate(&text, &bad).is_err());
}

#[test]
fn an_inertia_no_body_has_is_an_error_naming_the_link() {
    // a negative principal moment: refused
    let bad = PLANAR.replacen("ixx=\"", "ixx=\"-", 1);
    assert_ne!(bad, PLANAR);
    match generate(&bad, &Options::default()) {
        Err(e @ Error::Inertia { .. }) => assert!(e.to_string().contains("link"), "{e}"),
        other => panic!("expected an inertia error, got {:?}", other.err()),
    }
    // textbook data that break only the triangle inequality (Corke's PUMA 560 link 1: Izz alone): reported
    let m = generate(PUMA, &Options::default()).expect("the PUMA 560 generates");
    assert!(
        m.robot
            .inertia_warnings
            .iter()
            .any(|w| w.contains("link1") && w.contains("triangle")),
        "{:?}",
        m.robot.inertia_warnings
    );
}

/// `<robot name="r">` and `depth - 1` nested `<a>` (one a line), closed again.
fn nested(depth: usize) -> String {
    let n = depth - 1;
    format!(
        "<robot name=\"r\">\n{}{}</robot>\n",
        "<a>\n".repeat(n),
        "</a>".repeat(n)
    )
}

#[test]
fn deep_nesting_is_refused_before_parsing() {
    // deep enough to overflow the parsers' stack (wasm's at a few thousand levels, native's at 20,000)
    for depth in [65, 3_000, 20_000, 200_000] {
        let text = nested(depth);
        match generate(&text, &Options::default()) {
            Err(e @ Error::XmlLimit { .. }) => {
                let msg = e.to_string();
                assert!(
                    msg.contains("nesting limit") && msg.contains("64"),
                    "{depth}: {msg}"
                );
                // the 65th level, on line 65
                assert!(msg.contains("line 65:"), "{depth}: {msg}");
            }
            other => panic!(
                "{depth} levels: expected the nesting limit, got {:?}",
                other.err()
            ),
        }
        assert!(matches!(
            generate_graph(&text, &Options::default()),
            Err(Error::XmlLimit {
                limit: "nesting",
                max: 64,
                line: 65,
                ..
            })
        ));
    }
    // 64 levels are read (and refused for what they say, not for their depth)
    match generate(&nested(64), &Options::default()) {
        Err(Error::XmlLimit { .. }) => panic!("64 levels refused by the nesting limit"),
        Err(_) => {}
        Ok(_) => panic!("a robot without links was accepted"),
    }
    // tags in comments, CDATA, processing instructions and quoted values are not elements
    let inner = "<a>".repeat(1000);
    let hidden = PLANAR.replacen(
        "<robot name=\"planar2r\">",
        &format!(
            "<robot name=\"planar2r\"><!-- {inner} --><?pi {inner} ?><x y=\"{}\"/>",
            "&gt;".repeat(3)
        ),
        1,
    );
    assert_ne!(hidden, PLANAR);
    generate(&hidden, &Options::default()).expect("tags in comments and PIs do not nest");
    // self-closing elements do not nest
    let flat = PLANAR.replacen("</robot>", &format!("{}</robot>", "<a/>".repeat(1000)), 1);
    generate(&flat, &Options::default()).expect("1000 empty elements side by side");
}

#[test]
fn element_count_is_limited() {
    let max = 250_000;
    let text = format!("<robot name=\"r\">\n{}\n</robot>\n", "<a/>".repeat(max));
    match generate(&text, &Options::default()) {
        Err(e @ Error::XmlLimit { .. }) => {
            let msg = e.to_string();
            assert!(
                msg.contains("element-count limit") && msg.contains("250000"),
                "{msg}"
            );
            assert!(msg.contains("line 2:"), "{msg}");
        }
        other => panic!("expected the element-count limit, got {:?}", other.err()),
    }
    // tens of thousands (the largest real URDFs') are read
    let big = PLANAR.replacen(
        "</robot>",
        &format!("{}</robot>", "<gazebo/>\n".repeat(20_000)),
        1,
    );
    generate(&big, &Options::default()).expect("20,000 extra elements");
}

/// The message of `generate`'s error on `text`, checked short and quoting a cut value.
fn short_message(what: &str, text: &str) -> String {
    let msg = match generate(text, &Options::default()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("{what}: accepted"),
    };
    assert!(
        msg.chars().count() < 300,
        "{what}: {} characters: {}",
        msg.chars().count(),
        msg.chars().take(400).collect::<String>()
    );
    assert!(msg.contains("…"), "{what}: nothing cut: {msg}");
    assert!(msg.contains(" characters)"), "{what}: no length: {msg}");
    msg
}

#[test]
fn errors_quote_long_user_values_shortly() {
    // a 1 MB attribute (2^18 numbers where three belong)
    let numbers = vec!["0.1"; 1 << 18].join(" ");
    let text = PLANAR.replacen(
        "<origin xyz=\"0.5 0 0\"",
        &format!("<origin xyz=\"{numbers}\""),
        1,
    );
    assert_ne!(text, PLANAR);
    let msg = short_message("1 MB xyz", &text);
    assert!(
        msg.contains("\"0.1 0.1 0.1 ") && msg.contains(&format!("({} characters)", numbers.len())),
        "{msg}"
    );
    assert!(msg.contains("joint2") && msg.contains("xyz"), "{msg}");
    // a 1 MB name of two-byte characters, twice: cut between characters
    let name = "é".repeat(1 << 19);
    let text = PLANAR.replace("\"link2\"", &format!("\"{name}\""));
    let text = text.replacen(
        "<link name=\"world\">",
        &format!("<link name=\"{name}\"/><link name=\"world\">"),
        1,
    );
    let msg = short_message("1 MB duplicate name", &text);
    assert!(msg.contains("duplicate link name \"éé"), "{msg}");
    assert!(msg.contains(&format!("({} characters)", 1 << 19)), "{msg}");
    // a 1 MB joint type
    let kind = "h".repeat(1 << 20);
    let text = PLANAR.replacen("type=\"revolute\"", &format!("type=\"{kind}\""), 1);
    let msg = short_message("1 MB joint type", &text);
    assert!(msg.contains("joint1"), "{msg}");
    // a 1 MB number where one belongs
    let text = PLANAR.replacen(
        "value=\"1.2\"",
        &format!("value=\"{}\"", "9x".repeat(1 << 19)),
        1,
    );
    short_message("1 MB mass", &text);
    // short values are quoted whole
    let text = PLANAR.replacen("value=\"1.2\"", "value=\"abc\"", 1);
    let Err(e) = generate(&text, &Options::default()) else {
        panic!("a mass \"abc\" accepted")
    };
    let msg = e.to_string();
    assert!(msg.contains("\"abc\"") && !msg.contains('…'), "{msg}");
}

/// Non-ASCII whitespace before an attribute (a no-break space in text content or a quoted value) does not
/// split a character when an error looks for the attribute's name: the error names the bad number.
#[test]
fn unicode_whitespace_before_an_attribute_is_no_panic() {
    for space in ['\u{a0}', '\u{3000}', '\u{2003}'] {
        let text = PLANAR
            .replacen(
                "<robot name=\"planar2r\">",
                &format!("<robot name=\"planar2r\"><gazebo>a{space}b=\"c\"</gazebo>"),
                1,
            )
            .replacen("value=\"1.2\"", "value=\"abc\"", 1);
        assert_ne!(text, PLANAR);
        let Err(e) = generate(&text, &Options::default()) else {
            panic!("a mass \"abc\" accepted (space {space:?})")
        };
        assert!(e.to_string().contains("\"abc\""), "{e}");
    }
}

/// What is not a URDF at all is named: an empty file, binary data (a PNG), an XML text cut short (the line
/// it ends at), never the parser's "No elements found" for all three.
#[test]
fn empty_binary_and_truncated_files_say_which() {
    for text in ["", "\n  \n"] {
        let msg = refused("empty", text, &["malformed URDF", "the file is empty"]);
        assert!(!msg.contains("No elements"), "{msg}");
    }
    // the first bytes of a PNG, decoded as a browser's File.text() and the CLI do (invalid UTF-8 -> U+FFFD)
    let png: &[u8] = b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\x01\0";
    let text = String::from_utf8_lossy(png);
    let msg = refused("png", &text, &["not XML", "binary"]);
    assert!(
        msg.contains("U+001A at line 2"),
        "the first control character and its line: {msg}"
    );
    // plain text that is not XML
    refused(
        "text",
        "hello, world\n",
        &["not XML", "\"hello, world\"", "'<'"],
    );
    // cut after the first </link> (between elements): the text ends at that line with <robot> still open
    let lines: Vec<&str> = PLANAR.lines().collect();
    let upto = |n: usize| lines[..n].join("\n");
    let n = 1 + lines
        .iter()
        .position(|l| l.contains("</link>"))
        .expect("a link");
    let msg = refused(
        "cut after a link",
        &upto(n),
        &[&format!("ends early at line {n}"), "<robot> opened at line"],
    );
    assert!(!msg.contains("No elements"), "{msg}");
    // cut inside a tag: the line it ends at and the tag
    let k = lines
        .iter()
        .position(|l| l.contains("<joint "))
        .expect("a joint");
    let half = format!(
        "{}\n{}",
        upto(k),
        &lines[k][..lines[k].find("name").expect("name")]
    );
    refused(
        "cut inside a tag",
        &half,
        &[
            &format!("ends early at line {}", k + 1),
            "inside the tag <joint",
        ],
    );
    // a stray Latin-1 letter in a comment (not UTF-8) is text: the robot still reads
    let latin1 = PLANAR.replacen("<robot", "<!-- caf\u{fffd} --><robot", 1);
    assert!(generate(&latin1, &Options::default()).is_ok());
}

/// The CLI says the same for files: empty, binary, truncated.
#[cfg(not(target_family = "wasm"))]
#[test]
fn cli_names_empty_binary_and_truncated_files() {
    let dir = std::env::temp_dir().join(format!("symdyn-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let lines: Vec<&str> = PLANAR.lines().collect();
    let n = 1 + lines
        .iter()
        .position(|l| l.contains("</link>"))
        .expect("a link");
    let ends = format!("malformed URDF: the XML ends early at line {n}");
    let cases: [(&str, Vec<u8>, &str); 3] = [
        (
            "empty.urdf",
            Vec::new(),
            "malformed URDF: the file is empty",
        ),
        (
            "image.urdf",
            b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR".to_vec(),
            "malformed URDF: not XML: the file is binary",
        ),
        ("cut.urdf", lines[..n].join("\n").into_bytes(), &ends),
    ];
    for (name, bytes, want) in cases {
        let path = dir.join(name);
        std::fs::write(&path, bytes).expect("write");
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
            .args(["stats", path.to_str().expect("path")])
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(want), "{name}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

const FOURBAR: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/loops/fourbar.urdf"
));

#[test]
fn closed_chain_errors_quote_long_names_shortly() {
    // a 1 MB joint name in the <transmission>: not a joint of the robot
    let name = "j".repeat(1 << 20);
    let text = FOURBAR.replacen(
        "<joint name=\"crank\">",
        &format!("<joint name=\"{name}\">"),
        1,
    );
    assert_ne!(text, FOURBAR);
    let msg = short_message("1 MB transmission joint", &text);
    assert!(msg.contains("<transmission> names \"jjj"), "{msg}");
    assert!(msg.contains(&format!("({} characters)", 1 << 20)), "{msg}");
    // no transmission, and a 1 MB robot name: nothing driven
    let start = FOURBAR.find("<transmission").expect("a transmission");
    let end = FOURBAR.find("</transmission>").expect("its end") + "</transmission>".len();
    let undriven = format!("{}{}", &FOURBAR[..start], &FOURBAR[end..]);
    let robot = "r".repeat(1 << 20);
    let named = undriven.replacen("<robot name=\"", &format!("<robot name=\"{robot}"), 1);
    assert_ne!(named, undriven);
    let msg = short_message("1 MB robot name, nothing driven", &named);
    assert!(msg.contains("no joint is driven"), "{msg}");
}
