//! The header every exported file starts with: robot, DOF order, units, parameters, frames, base parameters,
//! each function's form and operation counts, version. URDF text only through `names::comment_text`.

use super::emit::Func;
use super::names::comment_text;
use super::syntax::num;
use crate::model::Model;
use crate::reduce::{Choice, Output};

/// A floating base's two orders: the configuration q (the base's position and quaternion, then the joints) and
/// the velocities (dq, ddq and every result: the base's twist in its frame, then the joints).
fn floating_lines(model: &Model) -> Vec<String> {
    let robot = &model.robot;
    let nb = crate::robot::BASE_DOFS;
    let mut h = vec![format!(
        "Floating base (free-flyer root at link {}; Pinocchio's conventions). Configuration order (q, {} entries):",
        comment_text(robot.floating.as_ref().map_or("", |f| f.link.as_str())),
        robot.config_len()
    )];
    let joint_kind = |d: &crate::robot::Dof, rate: bool| match (d.kind, rate) {
        (crate::robot::JointKind::Revolute, false) => "revolute, rad",
        (crate::robot::JointKind::Prismatic, false) => "prismatic, m",
        (crate::robot::JointKind::Revolute, true) => "revolute, rad/s",
        (crate::robot::JointKind::Prismatic, true) => "prismatic, m/s",
    };
    for (i, name) in robot.config_names().iter().enumerate() {
        let kind = match i {
            0..=2 => "base position in the world, m",
            3..=6 => "base orientation, unit quaternion x y z w",
            _ => joint_kind(&robot.dofs[i - 1], false),
        };
        h.push(format!("  q[{i}]: {} ({kind})", comment_text(name)));
    }
    h.push(format!(
        "Velocity order (dq, ddq and the results, {} entries; the base's wrench: force then moment):",
        robot.dofs.len()
    ));
    for (i, d) in robot.dofs.iter().enumerate() {
        let kind = match i {
            0..=2 => "base linear velocity in the base frame, m/s",
            _ if i < nb => "base angular velocity in the base frame, rad/s",
            _ => joint_kind(d, true),
        };
        h.push(format!("  v[{i}]: {} ({kind})", comment_text(&d.joint)));
    }
    h
}

/// What a closed chain's functions mean: which are the spanning tree's (the loops cut) and what forward
/// dynamics reads.
fn closed_chain_lines(
    model: &Model,
    c: &crate::recursion::closure::Closure,
    funcs: &[Func],
) -> Vec<String> {
    let passive: Vec<String> = c
        .passive
        .iter()
        .map(|&i| comment_text(&model.robot.dofs[i].joint))
        .collect();
    let mut h = vec![format!(
        "Closed chain: {} loop constraint rows; passive joints {}.",
        c.rows.len(),
        passive.join(", ")
    )];
    let has = |o: Output| funcs.iter().any(|f| f.output == o);
    let tree: Vec<&str> = [
        Output::P,
        Output::DP,
        Output::H,
        Output::N,
        Output::C,
        Output::HG,
        Output::Nle,
    ]
    .into_iter()
    .filter(|&o| has(o))
    .map(|o| o.function_name())
    .collect();
    if !tree.is_empty() {
        h.push(format!(
            "  the spanning tree's (the loops cut), in the DOF order above: {}; with the loops closed, P = tau_tree - J^T sigma (0 at the passive joints).",
            tree.join(", ")
        ));
    }
    if has(Output::FD) {
        h.push(
            "  forward_dynamics reads tau at the driven joints only (the passive joints' entries are not read) and gives the accelerations that keep the loops closed."
                .into(),
        );
    }
    h
}

/// Which functions the joint terms (friction, motor inertia) are part of: the DOF forces and what comes from
/// them, the motor inertia in H too, never the rigid bodies' gravity, coriolis or Christoffel terms.
fn joint_terms_line(model: &Model, funcs: &[Func]) -> String {
    let t = &model.robot.joint_terms;
    let terms: Vec<&str> = [
        (t.viscous, "Fv q' (viscous friction)"),
        (t.coulomb, "Fc sign(q') (Coulomb friction)"),
        (t.offset, "Fo (offset)"),
        (t.armature, "Ia q'' (motor inertia)"),
    ]
    .into_iter()
    .filter_map(|(on, what)| on.then_some(what))
    .collect();
    let with = |outs: &[Output]| -> Vec<&str> {
        funcs
            .iter()
            .filter(|f| outs.contains(&f.output))
            .map(|f| f.output.function_name())
            .collect()
    };
    let all = with(&[Output::P, Output::DP, Output::FD]);
    let h = if t.armature {
        with(&[Output::H])
    } else {
        Vec::new()
    };
    let without = with(&[Output::HG, Output::N, Output::C, Output::Nle]);
    let mut line = format!("Joint terms in each DOF's force: {}", terms.join(" + "));
    if !all.is_empty() {
        line.push_str(&format!("; in {}", all.join(", ")));
    }
    if !h.is_empty() {
        line.push_str(&format!("; the motor inertia also in {}", h.join(", ")));
    }
    if !without.is_empty() {
        line.push_str(&format!("; not in {}", without.join(", ")));
    }
    line.push('.');
    line
}

/// Header lines (without comment markers): robot, DOF order, units, parameters, counts, version. URDF text is
/// passed through `comment_text`. `kernel`: the name of the sine-and-cosine kernel the code calls, if any
/// (else each sine and cosine is a library call).
pub fn header(model: &Model, funcs: &[Func], what: &str, kernel: Option<&str>) -> Vec<String> {
    let mut h = Vec::new();
    h.push(format!(
        "{what} generated by symdyn {} from the URDF robot {}",
        env!("CARGO_PKG_VERSION"),
        comment_text(&model.robot.name)
    ));
    h.push(format!(
        "{} DOF, {} parameters. Units SI: rad, m (positions), rad/s, m/s, rad/s^2, m/s^2; N, N*m (forces); kg, kg*m^2.",
        model.dof(),
        match (param_names(model).is_empty(), model.base.is_some()) {
            (true, false) => "numeric",
            (true, true) => "numeric base",
            (false, false) => "symbolic",
            (false, true) => "symbolic base",
        }
    ));
    if model.robot.floating.is_some() {
        h.extend(floating_lines(model));
    } else {
        h.push("DOF order (index: joint, kind):".into());
    }
    for (i, d) in model.robot.dofs.iter().enumerate() {
        if model.robot.floating.is_some() {
            break;
        }
        h.push(format!(
            "  q[{i}]: {} ({})",
            comment_text(&d.joint),
            match d.kind {
                crate::robot::JointKind::Revolute => "revolute, rad",
                crate::robot::JointKind::Prismatic => "prismatic, m",
            }
        ));
    }
    let params = param_names(model);
    if !params.is_empty() {
        h.push(format!("Parameter order (params[0..{}]):", params.len()));
        for line in params.chunks(10) {
            h.push(format!("  {}", line.join(" ")));
        }
    }
    let map_written = funcs.iter().any(|f| f.output == Output::Theta);
    h.extend(frames_lines(model, &params, map_written));
    if let Some(b) = &model.base {
        h.extend(base_lines(b, !params.is_empty()));
    }
    let in_base: Vec<&str> = funcs
        .iter()
        .filter(|f| f.in_base_parameters)
        .map(|f| f.output.function_name())
        .collect();
    if !in_base.is_empty() {
        // a numeric model's base parameters are constants; a symbolic one computes them from its parameters
        let how = if params.is_empty() {
            "the URDF's inertial parameters grouped into their identifiable combinations, the grouped ones zero"
        } else {
            "params' inertial parameters grouped into their identifiable combinations, computed first"
        };
        h.push(format!(
            "Computed through the base parameters ({how}; the same results): {}.",
            in_base.join(", ")
        ));
    }
    if let Some(c) = &model.closure {
        h.extend(closed_chain_lines(model, c, funcs));
    }
    if !model.robot.joint_terms.is_empty() {
        h.push(joint_terms_line(model, funcs));
    }
    h.push("Operation counts (mul/add/trig; negation free; each sine and cosine once):".into());
    let formed = |f: &Func| f.formed.iter().filter(|l| !l.name.starts_with('t')).count();
    for f in funcs {
        let mut alt: String = f
            .alternatives
            .iter()
            .map(|(c, k)| {
                format!(
                    "; {} form would be {}/{}/{}",
                    choice_name(*c),
                    k.mul,
                    k.add,
                    k.trig
                )
            })
            .collect();
        if !f.closed_entries.is_empty() {
            let names: Vec<String> = f
                .closed_entries
                .iter()
                .map(|&x| match f.cols {
                    1 => format!("{}", x + 1),
                    cols => format!("({},{})", x / cols + 1, x % cols + 1),
                })
                .collect();
            alt = format!(
                "; entries {} from the closed form, the others from the recursion{alt}",
                names.join(" ")
            );
        }
        let sums = match formed(f) {
            0 => String::new(),
            k => format!("; {k} sines/cosines of compound angles by the sum formulas"),
        };
        if f.output == Output::Theta {
            h.push(format!(
                "  {}: {}/{}/0 (the parameter map above, once per parameter vector)",
                f.output.function_name(),
                f.counts.mul,
                f.counts.add
            ));
            continue;
        }
        h.push(format!(
            "  {}: {}/{}/{} ({} form{alt}{sums})",
            f.output.function_name(),
            f.counts.mul,
            f.counts.add,
            f.counts.trig,
            choice_name(f.chosen)
        ));
    }
    let any_trig = funcs.iter().any(|f| !f.angles.is_empty());
    h.push(match kernel {
        _ if !any_trig => "trig: none (these functions take no sine or cosine).".into(),
        Some(k) => format!(
            "trig: sines and cosines evaluated, all of a function's by one call of the vectorised kernel {k} (no libm call for |angle| <= 102943 rad)."
        ),
        None => "trig: sines and cosines evaluated, one library call each.".into(),
    });
    if funcs.iter().any(|f| formed(f) > 0) {
        h.push("Compound angles whose joints' sines and cosines are at hand are formed by the sum formulas, their mul/add counted.".into());
    }
    h.push(
        "Matrices are row-major where flat. Do not edit: regenerate with `symdyn export`.".into(),
    );
    h
}

/// Which body frames the model was computed in and, in a symbolic model, which frames its parameters are
/// about (with the linear map from the URDF frames' parameters when they are the internal frames').
fn frames_lines(model: &Model, params: &[String], map_written: bool) -> Vec<String> {
    let bodies = &model.robot.bodies;
    let moved: Vec<(usize, &crate::robot::frames::FrameChange)> = bodies
        .iter()
        .enumerate()
        .filter_map(|(k, b)| b.frame.as_ref().map(|f| (k, f)))
        .collect();
    if moved.is_empty() {
        return vec!["Computed in the URDF's link frames.".into()];
    }
    let mut h = vec![format!(
        "Computed in symdyn's internal body frames (modified DH / Khalil-Kleinfinger from the joint axes; \
         {} of {} bodies moved){}; joint-space results do not depend on them.",
        moved.len(),
        bodies.len(),
        if model.frame_alternatives.is_empty() {
            ""
        } else {
            ", each function in the frames (these, the URDF's or a variant) where it costs least"
        }
    )];
    if params.is_empty() {
        return h;
    }
    if moved.iter().all(|(_, f)| f.urdf_parameters) {
        h.push("Parameters XXk..Mk are about the URDF's link frames.".into());
        return h;
    }
    h.push(format!(
        "Parameters XXk..Mk are about symdyn's internal frames; from the URDF frames' (suffix _urdf{}):",
        if map_written {
            "; the function internal_parameters computes them"
        } else {
            ""
        }
    ));
    const NAMES: [&str; 10] = crate::robot::inertia::PARAM_NAMES;
    for (k, f) in moved {
        for (s, row) in f.parameter_map().iter().enumerate() {
            let terms: Vec<String> = (0..10)
                .filter(|&t| row[t] != 0.0)
                .map(|t| format!("{} {}{}_urdf", num(row[t]), NAMES[t], k + 1))
                .collect();
            h.push(format!("  {}{} = {}", NAMES[s], k + 1, terms.join(" + ")));
        }
    }
    h
}

/// What a model in base parameters computes with: each base parameter's definition over the standard ones
/// (the parameters XXk..Mk the frames line describes), which the texts name only by symdyn's own names.
fn base_lines(b: &crate::identify::BaseSubstitution, symbolic: bool) -> Vec<String> {
    let mut h = vec![if symbolic {
        format!(
            "The parameters are base parameters: the {} identifiable combinations of the {} standard ones \
             (XXk..Mk per body); P = Y_b(q, dq, ddq) theta_b. Their definitions:",
            b.base.len(),
            b.standard.len()
        )
    } else {
        format!(
            "Written in base parameters: the URDF's {} standard parameters grouped into {} identifiable \
             combinations, whose values are the constants; the same P. Their definitions:",
            b.standard.len(),
            b.base.len()
        )
    }];
    h.extend(b.base.iter().map(|p| format!("  {}", p.text)));
    h
}

pub fn choice_name(c: Choice) -> &'static str {
    match c {
        Choice::Closed => "closed",
        Choice::Recursive => "recursive",
        Choice::Mixed => "mixed",
    }
}

/// Parameter names, sanitised, in parameter order (empty in numeric mode).
pub fn param_names(model: &Model) -> Vec<String> {
    model
        .symbols
        .param_names
        .iter()
        .map(|p| super::names::identifier(p))
        .collect()
}
