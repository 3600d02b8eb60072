//! The loop-closing elements of a URDF, which URDF itself ignores: Isaac Sim's `<loop_joint>` (spherical,
//! revolute, fixed), Drake's `<drake:ball_constraint>` (spherical), and the joints that ROS `<transmission>`
//! elements drive. Part of the URDF door: only `urdf.rs` calls it, on the XML tree it read the robot from.

use super::urdf_elements::Place;
use super::xml_tree::El;
use super::{LoopKind, Vec3};
use crate::rules::error::{quoted, Error, Result};

/// A loop as written: anchor frames (pose in the link's frame) on two links.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopSpec {
    pub name: String,
    pub kind: LoopKind,
    pub link1: String,
    pub xyz1: Vec3,
    pub rpy1: Vec3,
    pub link2: String,
    pub xyz2: Vec3,
    pub rpy2: Vec3,
    /// Revolute only: the axis in the link1 anchor frame.
    pub axis: Option<Vec3>,
}

/// What the loop elements of a URDF say.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LoopElements {
    pub loops: Vec<LoopSpec>,
    /// Joints named by a `<transmission>` (driven), in document order.
    pub transmissions: Vec<String>,
}

/// The attribute `attr` of `el` as three finite numbers (0 0 0 when it is not there); an error names the line.
fn numbers(place: &Place, el: &El, attr: &str) -> Result<Vec3> {
    let xs = place.numbers::<3>(el, attr)?.unwrap_or_default();
    if xs.iter().all(|x| x.is_finite()) {
        return Ok(xs);
    }
    Err(place.error(
        el,
        format_args!(
            "attribute {attr}: {} (three finite numbers expected)",
            quoted(el.attr(attr).unwrap_or_default())
        ),
    ))
}

/// A loop element's error that is about the element as a whole, at its line.
fn topology(e: &El, what: &str, message: std::fmt::Arguments) -> Error {
    Error::Topology(format!("line {}: {what}: {message}", e.line))
}

fn loop_joint(e: &El, index: usize) -> Result<LoopSpec> {
    let name = e
        .attr("name")
        .map(str::to_string)
        .unwrap_or_else(|| format!("loop_joint {}", index + 1));
    let what = format!("loop_joint {}", quoted(&name));
    let place = Place {
        owner: &what,
        owner_tag: "loop_joint",
    };
    let kind = match e.attr("type") {
        Some("spherical") => LoopKind::Spherical,
        Some("revolute") => LoopKind::Revolute,
        Some("fixed") => LoopKind::Fixed,
        other => {
            return Err(topology(
                e,
                &what,
                format_args!(
                    "type {} is not supported (spherical, revolute or fixed)",
                    other.map_or("missing".to_string(), quoted)
                ),
            ))
        }
    };
    let anchor = |tag: &str| -> Result<(String, Vec3, Vec3)> {
        let a = e
            .child(tag)
            .ok_or_else(|| topology(e, &what, format_args!("<{tag} link=\"...\"/> is missing")))?;
        let link = a
            .attr("link")
            .ok_or_else(|| topology(a, &what, format_args!("<{tag}> has no link attribute")))?;
        Ok((
            link.to_string(),
            numbers(&place, a, "xyz")?,
            numbers(&place, a, "rpy")?,
        ))
    };
    let (link1, xyz1, rpy1) = anchor("link1")?;
    let (link2, xyz2, rpy2) = anchor("link2")?;
    let axis = match kind {
        LoopKind::Revolute => {
            let a = e.child("axis").ok_or_else(|| {
                topology(
                    e,
                    &what,
                    format_args!("a revolute loop needs <axis xyz=\"...\"/>"),
                )
            })?;
            Some(numbers(&place, a, "xyz")?)
        }
        _ => None,
    };
    Ok(LoopSpec {
        name,
        kind,
        link1,
        xyz1,
        rpy1,
        link2,
        xyz2,
        rpy2,
        axis,
    })
}

/// Drake: `<drake:ball_constraint>` with `drake:ball_constraint_body_A name=`, `..._body_B name=`,
/// `..._p_AP value=`, `..._p_BQ value=`.
fn ball_constraint(e: &El, index: usize) -> Result<LoopSpec> {
    let name = format!("ball_constraint_{}", index + 1);
    let what = format!("drake:ball_constraint {}", index + 1);
    let place = Place {
        owner: &what,
        owner_tag: "drake:ball_constraint",
    };
    let part = |tag: &str, attr: &str| -> Result<String> {
        e.child(&format!("drake:ball_constraint_{tag}"))
            .and_then(|c| c.attr(attr))
            .map(str::to_string)
            .ok_or_else(|| {
                topology(
                    e,
                    &what,
                    format_args!("<drake:ball_constraint_{tag} {attr}=\"...\"/> is missing"),
                )
            })
    };
    let (a, b) = (part("body_A", "name")?, part("body_B", "name")?);
    let p = |tag: &str| -> Result<Vec3> {
        match e.child(&format!("drake:ball_constraint_{tag}")) {
            Some(c) => numbers(&place, c, "value"),
            None => Ok([0.0; 3]),
        }
    };
    Ok(LoopSpec {
        name,
        kind: LoopKind::Spherical,
        link1: a,
        xyz1: p("p_AP")?,
        rpy1: [0.0; 3],
        link2: b,
        xyz2: p("p_BQ")?,
        rpy2: [0.0; 3],
        axis: None,
    })
}

/// The loop elements and transmissions among the children of `robot` (the URDF's root element).
pub(super) fn read(robot: &El) -> Result<LoopElements> {
    let mut out = LoopElements::default();
    let (mut nl, mut nb) = (0, 0);
    for e in &robot.children {
        match e.name.as_str() {
            "loop_joint" => {
                out.loops.push(loop_joint(e, nl)?);
                nl += 1;
            }
            "drake:ball_constraint" => {
                out.loops.push(ball_constraint(e, nb)?);
                nb += 1;
            }
            "transmission" => {
                for j in e.children.iter().filter(|c| c.name == "joint") {
                    if let Some(n) = j.attr("name") {
                        if !out.transmissions.iter().any(|t| t == n) {
                            out.transmissions.push(n.to_string());
                        }
                    }
                }
            }
            _ => {}
        }
    }
    Ok(out)
}
