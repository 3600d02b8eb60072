//! Issue 13: the model's cost does not depend on the URDF's link frames. tests/data/reframed/ holds the PUMA 560,
//! ur5, panda_arm and iiwa with every moving link's frame turned about its joint axis by a random angle and
//! shifted along it (scripts/make_reframed_robots.py). Their dynamics must equal Pinocchio's values for the
//! original robots (the fixtures), in every choice of frames, and their exported P and H must cost at most 10%
//! more than the original's.

mod common;
use symdyn::model::{Frames, Options};
use symdyn::pipeline::{generate, generate_graph};
use symdyn::robot::frames::internal;
use symdyn::{export, ExportOptions, Form, Target};

/// (name, original URDF, re-framed URDF, Pinocchio fixture of the original)
fn robots() -> Vec<(&'static str, &'static str, &'static str, common::Fixture)> {
    let (puma, puma_fx) = project_fixture!("robots/puma560.urdf", "puma560");
    let (ur5, ur5_fx) = reference!("ur5");
    let (panda, panda_fx) = reference!("panda_arm");
    let (iiwa, iiwa_fx) = reference!("iiwa");
    vec![
        ("puma560", puma, reframed!("puma560"), puma_fx),
        ("ur5", ur5, reframed!("ur5"), ur5_fx),
        ("panda_arm", panda, reframed!("panda_arm"), panda_fx),
        ("iiwa", iiwa, reframed!("iiwa"), iiwa_fx),
    ]
}

fn options(frames: Frames) -> Options {
    Options {
        frames,
        ..Options::default()
    }
}

#[test]
fn reframed_robots_match_pinocchio_in_every_choice_of_frames() {
    for (name, original, reframed, fx) in robots() {
        for (which, urdf) in [("original", original), ("re-framed", reframed)] {
            for frames in [Frames::Auto, Frames::Internal, Frames::Urdf] {
                let m = generate_graph(urdf, &options(frames)).expect("generates");
                assert_eq!(m.dof_names(), fx.dof_names, "{name}: DOF order");
                for (k, s) in fx.states.iter().enumerate() {
                    let d = m.eval(&s.state(), None, Form::Graph).expect("evaluates");
                    common::assert_dynamics(&format!("{name} {which} {frames:?} state {k}"), &d, s);
                }
            }
        }
    }
}

/// (mul, add) of an exported function, read from the C header's operation counts.
fn counts(code: &str, function: &str) -> (usize, usize) {
    let line = code
        .lines()
        .find(|l| {
            l.trim_start_matches([' ', '*'])
                .starts_with(&format!("{function}:"))
        })
        .unwrap_or_else(|| panic!("no count line for {function}"));
    let nums: Vec<usize> = line
        .split(':')
        .nth(1)
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .split('/')
        .map(|x| x.parse().unwrap())
        .collect();
    (nums[0], nums[1])
}

/// P and H of the re-framed robot's code cost at most 10 % more mul and add than the original's; the counts.
fn assert_within_ten_percent(
    what: &str,
    original: &str,
    reframed: &str,
    f: &str,
) -> (usize, usize) {
    let (om, oa) = counts(original, f);
    let (rm, ra) = counts(reframed, f);
    assert!(
        rm as f64 <= 1.1 * om as f64 && ra as f64 <= 1.1 * oa as f64,
        "{what} {f}: re-framed {rm}/{ra} against the original's {om}/{oa}"
    );
    (rm, ra)
}

/// Whether the exported H is its closed form (the header says which).
fn closed_h(code: &str) -> bool {
    code.lines()
        .any(|l| l.starts_with(" *   inertia_matrix: ") && l.contains("(closed form"))
}

fn exported(urdf: &str, frames: Frames) -> String {
    let m = generate(urdf, &options(frames)).expect("generates");
    export(&m, Target::C, &ExportOptions::default()).expect("exports")
}

#[test]
fn reframed_robots_cost_at_most_ten_percent_more() {
    for (name, original, reframed, _) in robots() {
        let a = exported(original, Frames::Auto);
        let b = exported(reframed, Frames::Auto);
        let in_urdf_frames = exported(reframed, Frames::Urdf);
        for f in ["inverse_dynamics", "inertia_matrix"] {
            let (rm, ra) = assert_within_ten_percent(name, &a, &b, f);
            // the re-framing is not harmless by itself: in its URDF frames the same robot's recursion costs far
            // more (H's closed form, where it is the one exported, is the same in any frames)
            if f == "inertia_matrix" && closed_h(&b) {
                continue;
            }
            let (um, ua) = counts(&in_urdf_frames, f);
            assert!(
                (um + ua) as f64 > 1.25 * (rm + ra) as f64,
                "{name} {f}: in the re-framed URDF's own frames {um}/{ua}, internal {rm}/{ra}"
            );
        }
    }
}

/// Symbolic models: with parameters that do not depend on the URDF's frames (the base parameters, or the internal
/// frames' own with `--internal-parameters`) the re-framed robots cost what the originals cost, within 10%. (In
/// the URDF frames' parameters, the default, each function first turns them into the internal frames': a
/// constant linear map whose cost is the re-framing's, +40% on the PUMA's P; README "Internal frames".)
#[test]
fn symbolic_reframed_robots_cost_at_most_ten_percent_more_in_frame_free_parameters() {
    for (name, original, reframed, _) in robots() {
        for (mode, base_params, internal_parameters) in
            [("base parameters", true, false), ("internal", false, true)]
        {
            let o = Options {
                symbolic: true,
                base_params,
                internal_parameters,
                ..Options::default()
            };
            let code = |urdf| {
                let m = generate(urdf, &o).expect("generates");
                export(&m, Target::C, &ExportOptions::default()).expect("exports")
            };
            let (a, b) = (code(original), code(reframed));
            for f in ["inverse_dynamics", "inertia_matrix"] {
                assert_within_ten_percent(&format!("{name} symbolic, {mode},"), &a, &b, f);
            }
        }
    }
}

#[test]
fn internal_frames_do_not_depend_on_the_urdf_frames() {
    for (name, original, reframed, _) in robots() {
        // the convention itself (the cost search after it may break ties differently on rounding)
        let o = options(Frames::Urdf);
        let a = internal(&generate_graph(original, &o).unwrap().robot, true);
        let b = internal(&generate_graph(reframed, &o).unwrap().robot, true);
        for (x, y) in a.bodies.iter().zip(&b.bodies) {
            let close = |p: f64, q: f64| (p - q).abs() <= 1e-9;
            let same = (0..3).all(|i| {
                close(x.pos[i], y.pos[i]) && (0..3).all(|j| close(x.rot[i][j], y.rot[i][j]))
            });
            assert!(
                same,
                "{name} {}: {:?} {:?} against {:?} {:?}",
                x.joint, x.rot, x.pos, y.rot, y.pos
            );
            assert_eq!(
                x.axis,
                [0.0, 0.0, 1.0],
                "{name} {}: joint axis is z",
                x.joint
            );
        }
    }
}

#[test]
fn symbolic_parameters_stay_the_urdf_frames_unless_asked() {
    for (name, _, reframed, fx) in robots() {
        for internal_parameters in [false, true] {
            let o = Options {
                symbolic: true,
                frames: Frames::Internal,
                internal_parameters,
                ..Options::default()
            };
            let m = generate_graph(reframed, &o).expect("generates");
            // at the parameters' own values (the URDF's, or the internal frames'), the same dynamics
            let s = &fx.states[0];
            let d = m.eval(&s.state(), None, Form::Graph).expect("evaluates");
            common::assert_dynamics(
                &format!("{name} symbolic internal={internal_parameters}"),
                &d,
                s,
            );
            // the URDF frames' values are the URDF's numbers: a moved body's XX differs between the two
            let urdf = generate_graph(reframed, &options(Frames::Urdf)).unwrap();
            let urdf_xx: Vec<f64> = urdf.robot.bodies.iter().map(|b| b.inertia.xx).collect();
            let xx: Vec<f64> = (0..m.robot.bodies.len())
                .map(|k| m.param_values[10 * k])
                .collect();
            if internal_parameters {
                assert_ne!(
                    xx, urdf_xx,
                    "{name}: internal parameters are the internal frames'"
                );
            } else {
                assert_eq!(xx, urdf_xx, "{name}: parameters are the URDF frames'");
            }
        }
    }
}

#[test]
fn the_parameter_map_takes_any_urdf_parameters_to_the_internal_frames() {
    // for random parameter vectors (not only the URDF's), the model in internal parameters at A theta equals
    // the model in URDF parameters at theta: A is the map the header prints
    let mut rng = common::Rng(7);
    for (name, _, reframed, fx) in robots() {
        let o = |internal_parameters| Options {
            symbolic: true,
            frames: Frames::Internal,
            internal_parameters,
            ..Options::default()
        };
        let urdf = generate_graph(reframed, &o(false)).unwrap();
        let internal = generate_graph(reframed, &o(true)).unwrap();
        let theta: Vec<f64> = urdf
            .param_values
            .iter()
            .map(|v| v * (1.0 + rng.sym(0.5)))
            .collect();
        let mut mapped = theta.clone();
        for (k, b) in internal.robot.bodies.iter().enumerate() {
            if let Some(f) = &b.frame {
                for (s, row) in f.parameter_map().iter().enumerate() {
                    mapped[10 * k + s] = (0..10).map(|t| row[t] * theta[10 * k + t]).sum();
                }
            }
        }
        let s = fx.states[1].state();
        let a = urdf.eval(&s, Some(&theta), Form::Graph).unwrap();
        let b = internal.eval(&s, Some(&mapped), Form::Graph).unwrap();
        let scale = a.tau.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for i in 0..a.tau.len() {
            assert!(
                (a.tau[i] - b.tau[i]).abs() <= 1e-9 * scale,
                "{name} tau[{i}]: {} against {}",
                a.tau[i],
                b.tau[i]
            );
        }
        let code = export(&internal, Target::C, &ExportOptions::default()).unwrap();
        assert!(
            code.contains("about symdyn's internal frames"),
            "{name}: header says which"
        );
        // the map as the header prints it (12 digits), applied to theta, gives the same dynamics
        let names: Vec<String> = (1..=internal.robot.bodies.len())
            .flat_map(|k| {
                ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"]
                    .map(|p| format!("{p}{k}"))
            })
            .collect();
        let printed = printed_map(&code, &names);
        assert!(!printed.is_empty(), "{name}: header lists the map");
        let mut from_header = theta.clone();
        for (i, row) in &printed {
            from_header[*i] = row.iter().map(|(j, w)| w * theta[*j]).sum();
        }
        let c = internal.eval(&s, Some(&from_header), Form::Graph).unwrap();
        for i in 0..a.tau.len() {
            assert!(
                (a.tau[i] - c.tau[i]).abs() <= 1e-9 * scale,
                "{name} tau[{i}] with the header's map: {} against {}",
                a.tau[i],
                c.tau[i]
            );
        }
    }
}

/// The header's map lines ` *   XX1 = 0.12 XX1_urdf + -0.67 XY1_urdf ...`: (parameter index, [(index, weight)]).
fn printed_map(code: &str, names: &[String]) -> Vec<(usize, Vec<(usize, f64)>)> {
    let index = |n: &str| names.iter().position(|x| x == n);
    code.lines()
        .filter_map(|l| l.strip_prefix(" *   "))
        .filter(|l| l.contains("_urdf"))
        .map(|l| {
            let (lhs, rhs) = l.split_once(" = ").expect("a map line has =");
            let i = index(lhs).unwrap_or_else(|| panic!("{lhs} is a parameter"));
            let row = rhs
                .split(" + ")
                .map(|t| {
                    let (w, v) = t.split_once(' ').expect("weight and parameter");
                    let v = v.strip_suffix("_urdf").expect("a URDF frames' parameter");
                    (
                        index(v).expect("a parameter"),
                        w.parse::<f64>().expect("a weight"),
                    )
                })
                .collect();
            (i, row)
        })
        .collect()
}
