//! The command line's text layouts: the summary of `generate`, the warnings, the reduction table of `stats`,
//! and the steps of `trace` (the JSON forms are the library's serialisations).

use crate::export::trace::Trace;
use crate::identify::regressor::RegressorStats;
use crate::identify::Identification;
use crate::model::stats::Stats;
use crate::model::Model;
use crate::rules::error::clip;
use std::fmt::Write;

/// The summary `generate` prints.
pub(super) fn summary(model: &Model, out: &mut String) {
    let _ = writeln!(
        out,
        "robot {}: {} DOF, {} moving bodies, {}{} mode",
        model.robot.name,
        model.dof(),
        model.robot.bodies.len(),
        if model.robot.floating.is_some() {
            "floating base (free-flyer root), "
        } else {
            ""
        },
        if model.options.symbolic {
            "symbolic"
        } else {
            "numeric"
        }
    );
    for (i, d) in model.robot.dofs.iter().enumerate() {
        if i < model.robot.base_dofs() {
            let what = if i < 3 { "linear" } else { "angular" };
            let _ = writeln!(
                out,
                "  v{} = {} (the base's {what} velocity in its frame)",
                i + 1,
                d.joint
            );
            continue;
        }
        let _ = writeln!(
            out,
            "  q{} = {} ({:?}{})",
            i + 1,
            d.joint,
            d.kind,
            if d.continuous { ", continuous" } else { "" }
        );
    }
    if let Some(cl) = &model.closure {
        let names = |ix: &[usize]| {
            ix.iter()
                .map(|&i| model.robot.dofs[i].joint.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(
            out,
            "closed chain: {} loops ({}), {} constraint rows ({}){}; driven: {}; passive: {}",
            model.robot.loops.len(),
            model
                .robot
                .loops
                .iter()
                .map(|l| format!("{} {:?}", l.name, l.kind).to_lowercase())
                .collect::<Vec<_>>()
                .join(", "),
            cl.rows.len(),
            cl.rows
                .iter()
                .map(|r| r.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            if cl.dropped.is_empty() {
                String::new()
            } else {
                format!("; identically zero, dropped: {}", cl.dropped.join(", "))
            },
            names(&cl.active),
            names(&cl.passive)
        );
    }
    let c = model.graph.counts(&model.tau, &model.symbols);
    let _ = writeln!(
        out,
        "phase 1, Newton-Euler graph: {} nodes, {} operations ({} mul, {} add, {} trig)",
        model.graph.len(),
        model.graph.op_nodes(&model.tau),
        c.mul,
        c.add,
        c.trig
    );
    let _ = writeln!(out, "output functions (customised recursion):");
    for o in &model.outputs {
        let c = o.recursive.unwrap_or_default();
        let _ = writeln!(
            out,
            "  {:<4} {} mul, {} add, {} trig",
            o.output.name(),
            c.mul,
            c.add,
            c.trig
        );
    }
    let _ = writeln!(out, "phase 2, fully developed expressions:");
    let _ = writeln!(out, "  {:<8} {:>8} {:>8}", "name", "addends", "factors");
    for e in &model.expressions {
        if !e.developed.is_zero() {
            let _ = writeln!(
                out,
                "  {:<8} {:>8} {:>8}",
                e.name,
                e.developed.len(),
                e.developed.factor_count()
            );
        }
    }
    let total: usize = model.expressions.iter().map(|e| e.developed.len()).sum();
    let _ = writeln!(
        out,
        "  total {} addends in {} non-zero expressions ({} cancelled addends dropped)",
        total,
        model
            .expressions
            .iter()
            .filter(|e| !e.developed.is_zero())
            .count(),
        model.dropped_addends()
    );
    not_developed(model, out);
}

/// Inertias that are only nearly physical, and rpy angles probably meant as right angles, which keep the model
/// from being the customised one (names cut when long).
pub(super) fn near_right_angles(model: &Model, out: &mut String) {
    for w in model
        .robot
        .inertia_warnings
        .iter()
        .chain(&model.robot.ignored)
    {
        let _ = writeln!(out, "warning: {}", clip(w));
    }
    let near = &model.robot.near_right_angles;
    if near.is_empty() {
        return;
    }
    let worst = near.iter().fold(0.0f64, |a, n| a.max(n.distance));
    let _ = writeln!(
        out,
        "warning: {} rpy angles are near a multiple of pi/2 but not taken as one (sin/cos not exact, so the model \
         is larger than the customised one); snap them with --snap-angles {:.0e}:",
        near.len(),
        (worst * 2.0).max(1e-8)
    );
    for n in near.iter().take(8) {
        let _ = writeln!(
            out,
            "  {}: {} is {:.3e} from {}",
            clip(&n.element),
            n.value,
            n.distance,
            n.nearest
        );
    }
}

/// The expressions whose development was tried and did not complete, with the reason (first few in text).
fn not_developed(model: &Model, out: &mut String) {
    const SHOWN: usize = 12;
    if model.undeveloped.is_empty() {
        return;
    }
    let _ = writeln!(
        out,
        "  not developed ({}; their graph form stands in):",
        model.undeveloped.len()
    );
    for u in model.undeveloped.iter().take(SHOWN) {
        let _ = writeln!(out, "    {}: {}", u.name, u.message);
    }
    if model.undeveloped.len() > SHOWN {
        let _ = writeln!(
            out,
            "    ... and {} more (symdyn stats --json lists them all)",
            model.undeveloped.len() - SHOWN
        );
    }
}

/// The reduction table and choices `stats` prints.
pub(super) fn stats(
    r: &Model,
    st: &Stats,
    ident: Option<(&Identification, &RegressorStats)>,
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "robot {} ({} DOF, {}; {})",
        r.robot.name,
        r.dof(),
        if r.options.symbolic {
            "symbolic parameters"
        } else {
            "numeric parameters"
        },
        r.robot.base_model()
    );
    let _ = writeln!(
        out,
        "\n{:<40} {:>9} {:>8} {:>8} {:>6}",
        "phase (all expressions)", "addends", "mul", "add", "trig"
    );
    for p in &st.phases {
        let _ = writeln!(
            out,
            "{:<40} {:>9} {:>8} {:>8} {:>6}",
            p.label, p.counts.addends, p.counts.ops.mul, p.counts.ops.add, p.counts.ops.trig
        );
    }
    let _ = writeln!(
        out,
        "identities applied: {}; identical expressions: {}; cancelled addends dropped: {}",
        st.identities, st.identical_expressions, st.dropped_addends
    );
    if !st.reduction_limited.is_empty() {
        let _ = writeln!(
            out,
            "reductions cut short by a limit (still exact, less reduced): {}",
            st.reduction_limited
                .iter()
                .map(|l| format!("{} ({})", l.name, l.limit))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let ap = st.approximations;
    let _ = writeln!(
        out,
        "numbers taken as exact by a tolerance (src/numeric.rs): {} cancelled addends, {} coefficients equated, \
         {} angle numbers gridded, {} constants rounded to 0, {} angles snapped to a multiple of pi/2; \
         internal frames: {} numbers snapped (parallel axes, zero normals, 0 and 1 entries), {} rounded to 12 digits",
        ap.cancelled,
        ap.equated,
        ap.gridded,
        ap.rounded,
        ap.snapped,
        ap.frames_snapped,
        ap.frames_rounded
    );
    let ne = st.newton_euler.ops;
    let _ = writeln!(
        out,
        "Newton-Euler graph of P: {} mul, {} add, {} trig",
        ne.mul, ne.add, ne.trig
    );
    let _ = writeln!(
        out,
        "\n{:<8} {:>10} {:>18} {:>18}",
        "output", "chosen", "closed mul/add", "recursive mul/add"
    );
    for o in &st.outputs {
        let show = |c: Option<crate::rules::cost::OpCounts>| {
            c.map_or("not developed".to_string(), |c| {
                format!("{}/{}", c.mul, c.add)
            })
        };
        let _ = writeln!(
            out,
            "{:<8} {:>10} {:>18} {:>18}",
            o.output.name(),
            format!("{:?}", o.chosen).to_lowercase(),
            show(o.closed),
            show(o.recursive)
        );
    }
    let in_base: Vec<&str> = st
        .outputs
        .iter()
        .filter(|o| o.in_base_parameters)
        .map(|o| o.output.name())
        .collect();
    if !in_base.is_empty() {
        let _ = writeln!(
            out,
            "recursions computed through the base parameters (the grouped parameters moved into those they group \
             with; the same results): {}",
            in_base.join(", ")
        );
    }
    for o in &st.outputs {
        if let Some(m) = o.mixed {
            let _ = writeln!(
                out,
                "{} mixed (some entries from the closed form, the others from the recursion): {}/{}",
                o.output.name(),
                m.mul,
                m.add
            );
        }
    }
    let _ = writeln!(
        out,
        "\n{:<8} {:>9} {:>9} {:>7} {:>7}",
        "expr", "addends", "reduced", "mul", "add"
    );
    for e in &st.expressions {
        let crate::model::stats::ExprStats::Developed {
            name,
            developed,
            reduced,
            ..
        } = e
        else {
            continue;
        };
        if developed.addends == 0 {
            continue;
        }
        let after = reduced.unwrap_or(*developed);
        let _ = writeln!(
            out,
            "{:<8} {:>9} {:>9} {:>7} {:>7}",
            name, developed.addends, after.addends, after.ops.mul, after.ops.add
        );
    }
    not_developed(r, &mut out);
    if let Some((id, rs)) = ident {
        let _ = writeln!(
            out,
            "\nbase parameters: {} of {} standard ({}); not identifiable: {}",
            id.rank,
            id.params.len(),
            id.method_text(),
            if id.unidentifiable.is_empty() {
                "none".to_string()
            } else {
                id.unidentifiable.join(" ")
            }
        );
        for (b, v) in id.base.iter().zip(id.base_values(&id.values)) {
            let _ = writeln!(out, "  {}    (= {v:.6}; {})", b.text, b.source.as_str());
        }
        match &rs.not_developed {
            Some(why) => {
                let _ = writeln!(out, "regressor entries not developed: {why}");
            }
            None => {
                let c = |k: crate::model::stats::Counts| {
                    format!(
                        "{} addends ({} mul, {} add)",
                        k.addends, k.ops.mul, k.ops.add
                    )
                };
                let _ = writeln!(
                    out,
                    "regressor Y: {} of {} entries non-zero; developed {}, reduced {}; its Y_b columns: developed {}, reduced {}",
                    rs.non_zero,
                    rs.entries,
                    c(rs.developed),
                    c(rs.reduced),
                    c(rs.base_developed),
                    c(rs.base_reduced)
                );
            }
        }
    }
    out
}

/// The identity applications `trace` prints, step by step.
pub(super) fn trace(t: &Trace) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} addends developed, {} after {} identity applications",
        t.name, t.developed_addends, t.reduced_addends, t.identities
    );
    for (k, c) in &t.counts {
        let _ = writeln!(out, "  {k}: {c}");
    }
    for (i, s) in t.steps.iter().enumerate() {
        let _ = writeln!(
            out,
            "{:>5}. {}: {}  and  {}{}  ->  {}{}",
            i + 1,
            s.identity,
            s.compared[0],
            s.compared[1],
            s.also
                .iter()
                .map(|a| format!("  and  {a}"))
                .collect::<String>(),
            if s.produced.is_empty() {
                "0".to_string()
            } else {
                s.produced.join(" ")
            },
            if s.united.is_empty() {
                String::new()
            } else {
                format!("  (united: {})", s.united.join(", "))
            }
        );
    }
    if t.truncated {
        let _ = writeln!(out, "  ... (the first {} steps shown)", t.steps.len());
    }
    out
}

/// `identify --format text`: the estimates with their standard deviations, the condition number, the
/// residual per joint and the validation's error.
pub fn identification(
    id: &crate::identify::Identification,
    e: &crate::identify::estimate::Estimation,
) -> String {
    let mut s = format!(
        "{} samples of {} joints; {} base parameters ({})\ncondition number of the observation matrix: {:.4e}\n\n",
        e.samples,
        e.joints.len(),
        e.base_parameters.len(),
        id.method_text(),
        e.condition_number
    );
    let width = e
        .base_parameters
        .iter()
        .map(|p| p.name.len())
        .max()
        .unwrap_or(4)
        .max(9);
    s += &format!(
        "{:<width$}  {:>14}  {:>12}  {:>10}\n",
        "parameter", "value", "std", "std %"
    );
    for p in &e.base_parameters {
        s += &format!(
            "{:<width$}  {:>14.6e}  {:>12.4e}  {:>10.3}\n",
            p.name, p.value, p.std, p.relative_std
        );
    }
    s += "\njoint residuals (RMS)";
    if e.validation.is_some() {
        s += ", validation error (RMS)";
    }
    s += "\n";
    for (j, name) in e.joints.iter().enumerate() {
        s += &format!("  {name}: {:.4e}", e.residual_rms[j]);
        if let Some(v) = &e.validation {
            s += &format!("  {:.4e}", v.rms_error[j]);
        }
        s += "\n";
    }
    for w in &e.warnings {
        s += &format!("warning: {w}\n");
    }
    s
}
