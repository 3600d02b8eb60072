//! URDF text -> `Robot`. The one door for the URDF format: the text is checked (`urdf_text`), read once into an
//! XML tree (`xml_tree`), its elements into plain values (`urdf_elements`, `loops`), and every check on what
//! they say happens here.

use super::urdf_elements::{Geometry, JointType, RobotSpec, VisualSpec};
use super::urdf_text::{check_is_text, check_xml_shape};
use super::{
    Anchor, Body, Dof, Drive, Inertia10, JointKind, Loop, Mat3, Robot, TreeJoint, TreeLink,
    TreeMimic, Vec3, Visual,
};
use crate::robot::mat3::{mat_mul, mat_vec, rpy_matrix, transpose, IDENTITY};
use crate::rules::error::{Error, Result};
use crate::rules::limits::{MAX_BODIES, MAX_URDF_BYTES};
use crate::rules::numeric::{UNIT_AXIS_TOL, ZERO_AXIS_TOL};
use std::collections::HashMap;

fn check3(element: String, attribute: &'static str, v: &[f64; 3]) -> Result<Vec3> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(*v)
    } else {
        Err(Error::BadNumber {
            element,
            attribute,
            value: format!("{} {} {}", v[0], v[1], v[2]),
        })
    }
}

fn check1(element: &str, attribute: &'static str, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::BadNumber {
            element: element.to_string(),
            attribute,
            value: x.to_string(),
        })
    }
}

struct LinkPlace {
    /// The moving body the link is welded to (None: the world, or a floating base when `on_base`).
    body: Option<usize>,
    /// Welded to a floating base (its frame is then the one `rot` and `pos` are in).
    on_base: bool,
    rot: Mat3,
    pos: Vec3,
}

/// Read a URDF into a `Robot` (gravity set to `gravity`). `mimic`: honour `<mimic>` (else mimic joints are DOFs).
pub fn robot_from_urdf(text: &str, gravity: Vec3, mimic: bool) -> Result<Robot> {
    robot_from_urdf_snapped(
        text,
        gravity,
        mimic,
        crate::rules::numeric::RIGHT_ANGLE_TOL,
        false,
    )
}

/// An rpy angle within `snap` of a multiple of pi/2 becomes it; one merely near (within `NEAR_RIGHT_ANGLE`) is
/// recorded for the report.
fn snap_rpy(rpy: Vec3, snap: f64, element: &str, near: &mut Vec<super::NearRightAngle>) -> Vec3 {
    let mut out = rpy;
    for (k, x) in out.iter_mut().enumerate() {
        let (r, d) = crate::rules::numeric::nearest_right_angle(*x);
        if d == 0.0 {
            continue;
        }
        if d <= snap {
            *x = r;
            crate::rules::numeric::note(crate::rules::numeric::Rule::Snapped, 1);
        } else if d <= crate::rules::numeric::NEAR_RIGHT_ANGLE {
            near.push(super::NearRightAngle {
                element: format!("{element} rpy[{k}]"),
                value: rpy[k],
                nearest: r,
                distance: d,
            });
        }
    }
    out
}

/// `robot_from_urdf` with rpy angles within `snap` of a multiple of pi/2 taken as that multiple (the default is
/// `RIGHT_ANGLE_TOL`; `--snap-angles TOL` raises it for URDFs that write 1.5708).
/// `floating`: add a free joint at the root link (a URDF's own `floating` joint from its root makes the robot
/// float either way).
pub fn robot_from_urdf_snapped(
    text: &str,
    gravity: Vec3,
    mimic: bool,
    snap: f64,
    floating: bool,
) -> Result<Robot> {
    let mut near: Vec<super::NearRightAngle> = Vec::new();
    let mut inertia_warnings: Vec<String> = Vec::new();
    let mut ignored: Vec<String> = Vec::new();
    if text.len() > MAX_URDF_BYTES {
        return Err(Error::TooLarge {
            size: text.len(),
            limit: MAX_URDF_BYTES,
        });
    }
    // before the parser runs over the text
    check_is_text(text)?;
    check_xml_shape(text)?;
    let xml = super::xml_tree::parse(text)?;
    let u = super::urdf_elements::read(&xml)?;
    check3("gravity".into(), "xyz", &gravity)?;

    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, l) in u.links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(Error::DuplicateName {
                kind: "link",
                name: l.name.clone(),
            });
        }
    }
    let mut joint_names: HashMap<&str, usize> = HashMap::new();
    for (i, j) in u.joints.iter().enumerate() {
        if joint_names.insert(j.name.as_str(), i).is_some() {
            return Err(Error::DuplicateName {
                kind: "joint",
                name: j.name.clone(),
            });
        }
    }
    // Topology: every joint's links exist, each link has at most one parent joint, one root, no cycle.
    let mut parent_joint: Vec<Option<usize>> = vec![None; u.links.len()];
    let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); u.links.len()];
    for (ji, j) in u.joints.iter().enumerate() {
        let p = *link_index
            .get(j.parent.as_str())
            .ok_or_else(|| Error::MissingLink {
                joint: j.name.clone(),
                role: "parent",
                link: j.parent.clone(),
            })?;
        let c = *link_index
            .get(j.child.as_str())
            .ok_or_else(|| Error::MissingLink {
                joint: j.name.clone(),
                role: "child",
                link: j.child.clone(),
            })?;
        if let Some(other) = parent_joint[c] {
            return Err(Error::Topology(format!(
                "link \"{}\" is the child of two joints, \"{}\" and \"{}\" (closed chains are not read from URDF)",
                j.child, u.joints[other].name, j.name
            )));
        }
        parent_joint[c] = Some(ji);
        child_joints[p].push(ji);
    }
    let roots: Vec<usize> = (0..u.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    match roots.len() {
        0 if u.links.is_empty() => return Err(Error::Topology("the robot has no links".into())),
        0 => {
            return Err(Error::Topology(format!(
                "the joints form a cycle: every link has a parent (e.g. link \"{}\" through joint \"{}\")",
                u.links[0].name,
                u.joints[parent_joint[0].unwrap_or(0)].name
            )))
        }
        1 => {}
        _ => {
            let names: Vec<String> = roots.iter().map(|&l| format!("\"{}\"", u.links[l].name)).collect();
            return Err(Error::Topology(format!("several root links (links without a parent joint): {}", names.join(", "))));
        }
    }

    let root = roots[0];
    // the floating base: the child of the URDF's floating joint (which must leave the root), or, asked for,
    // the root link itself
    let floating_joints: Vec<usize> = (0..u.joints.len())
        .filter(|&ji| u.joints[ji].joint_type == JointType::Floating)
        .collect();
    if let Some(&ji) = floating_joints.get(1) {
        return Err(Error::Topology(format!(
            "joints \"{}\" and \"{}\" are both floating: a robot has at most one free joint, at its root",
            u.joints[floating_joints[0]].name, u.joints[ji].name
        )));
    }
    let mut floating_base: Option<super::FloatingBase> = None;
    if let Some(&ji) = floating_joints.first() {
        let j = &u.joints[ji];
        if link_index[j.parent.as_str()] != root {
            return Err(Error::Topology(format!(
                "floating joint \"{}\" leaves link \"{}\", not the root link \"{}\": a free joint connects the \
                 world (the root link) to the base",
                j.name, j.parent, u.links[root].name
            )));
        }
        let jel = format!("joint \"{}\" <origin>", j.name);
        check3(jel.clone(), "xyz", &j.origin.xyz)?;
        let rpy = check3(jel.clone(), "rpy", &j.origin.rpy)?;
        floating_base = Some(super::FloatingBase {
            link: j.child.clone(),
            joint: Some(j.name.clone()),
            inertia: Inertia10::default(),
            rot: rpy_matrix(snap_rpy(rpy, snap, &jel, &mut near)),
        });
    } else if floating {
        floating_base = Some(super::FloatingBase {
            link: u.links[root].name.clone(),
            joint: None,
            inertia: Inertia10::default(),
            rot: IDENTITY,
        });
    }

    // Depth-first traversal from the root, children in declaration order.
    let mut place: Vec<Option<LinkPlace>> = (0..u.links.len()).map(|_| None).collect();
    place[root] = Some(LinkPlace {
        body: None,
        on_base: floating_base.as_ref().is_some_and(|f| f.joint.is_none()),
        rot: IDENTITY,
        pos: [0.0; 3],
    });
    let mut bodies: Vec<Body> = Vec::new();
    let mut dofs: Vec<Dof> = Vec::new();
    let mut tree_joints: Vec<TreeJoint> = Vec::new();
    let mut mimic_of: Vec<(usize, String, f64, f64)> = Vec::new(); // (body, mimicked joint, multiplier, offset)
    let mut stack = vec![roots[0]];
    let mut order = Vec::new();
    while let Some(l) = stack.pop() {
        order.push(l);
        for &ji in child_joints[l].iter().rev() {
            stack.push(link_index[u.joints[ji].child.as_str()]);
        }
    }
    if order.len() < u.links.len() {
        // one root, yet links it does not reach: they sit on a cycle of joints (or hang from one)
        let mut reached = vec![false; u.links.len()];
        order.iter().for_each(|&l| reached[l] = true);
        let unreached: Vec<usize> = (0..u.links.len()).filter(|&l| !reached[l]).collect();
        let links: Vec<String> = unreached
            .iter()
            .map(|&l| format!("\"{}\"", u.links[l].name))
            .collect();
        let joints: Vec<String> = unreached
            .iter()
            .filter_map(|&l| parent_joint[l].map(|j| format!("\"{}\"", u.joints[j].name)))
            .collect();
        return Err(Error::Topology(format!(
            "the joints form a cycle unreachable from the root link \"{}\": links {} (joints {})",
            u.links[roots[0]].name,
            links.join(", "),
            joints.join(", ")
        )));
    }
    // Bodies and DOFs in depth-first preorder of links, children in declaration order (Pinocchio's order).
    for &c in &order {
        let Some(ji) = parent_joint[c] else { continue };
        {
            let j = &u.joints[ji];
            let l = link_index[j.parent.as_str()];
            let jel = format!("joint \"{}\" <origin>", j.name);
            let xyz = check3(jel.clone(), "xyz", &j.origin.xyz)?;
            let rpy = check3(jel, "rpy", &j.origin.rpy)?;
            let rpy = snap_rpy(
                rpy,
                snap,
                &format!("joint \"{}\" <origin>", j.name),
                &mut near,
            );
            let lp = place[l]
                .as_ref()
                .expect("parent placed before child in depth-first order");
            let rot = mat_mul(&lp.rot, &rpy_matrix(rpy));
            let pos = {
                let v = mat_vec(&lp.rot, &xyz);
                [lp.pos[0] + v[0], lp.pos[1] + v[1], lp.pos[2] + v[2]]
            };
            let parent_body = lp.body;
            let on_base = lp.on_base;
            if j.joint_type == JointType::Floating {
                // the base frame is the child link's: what hangs from it is placed in it
                place[c] = Some(LinkPlace {
                    body: None,
                    on_base: true,
                    rot: IDENTITY,
                    pos: [0.0; 3],
                });
                tree_joints.push(TreeJoint {
                    name: j.name.clone(),
                    kind: "floating".into(),
                    parent: j.parent.clone(),
                    child: j.child.clone(),
                    xyz,
                    rpy,
                    axis: [0.0; 3],
                    dof: None,
                    mimic: None,
                });
                continue;
            }
            if parent_body.is_none() && !on_base && floating_base.is_some() {
                return Err(Error::Topology(format!(
                    "joint \"{}\" attaches link \"{}\" to the world beside the floating base \"{}\": \
                     with a floating base, every moving link hangs from the base",
                    j.name,
                    j.child,
                    floating_base.as_ref().map_or("", |f| f.link.as_str())
                )));
            }
            let kind = match j.joint_type {
                JointType::Fixed => None,
                JointType::Revolute | JointType::Continuous => Some(JointKind::Revolute),
                JointType::Prismatic => Some(JointKind::Prismatic),
                other => {
                    return Err(Error::Unsupported {
                        joint: j.name.clone(),
                        kind: other.name().into(),
                    })
                }
            };
            let axis_raw = check3(format!("joint \"{}\" <axis>", j.name), "xyz", &j.axis)?;
            let mut dof_of_joint = None;
            let mut tree_mimic = None;
            match kind {
                None => {
                    // a fixed joint does not move, so the motion its <mimic> would copy has nowhere to go
                    if j.mimic.is_some() && mimic {
                        ignored.push(format!(
                            "joint {}: <mimic> on a fixed joint, which does not move (ignored)",
                            crate::rules::error::quoted(&j.name)
                        ));
                    }
                    place[c] = Some(LinkPlace {
                        body: parent_body,
                        on_base,
                        rot,
                        pos,
                    });
                }
                Some(kind) => {
                    let n = axis_raw.iter().map(|x| x * x).sum::<f64>().sqrt();
                    if n < ZERO_AXIS_TOL {
                        return Err(Error::BadNumber {
                            element: format!("joint \"{}\" <axis>", j.name),
                            attribute: "xyz",
                            value: "0 0 0 (the axis must not be zero)".into(),
                        });
                    }
                    let axis = if (n - 1.0).abs() < UNIT_AXIS_TOL {
                        axis_raw
                    } else {
                        axis_raw.map(|x| x / n)
                    };
                    let body = bodies.len();
                    let mut drive = Drive {
                        dof: usize::MAX,
                        multiplier: 1.0,
                        offset: 0.0,
                    };
                    match j.mimic.as_ref().filter(|_| mimic) {
                        Some(m) => {
                            let mult = check1(
                                &format!("joint \"{}\" <mimic>", j.name),
                                "multiplier",
                                m.multiplier.unwrap_or(1.0),
                            )?;
                            let off = check1(
                                &format!("joint \"{}\" <mimic>", j.name),
                                "offset",
                                m.offset.unwrap_or(0.0),
                            )?;
                            mimic_of.push((body, m.joint.clone(), mult, off));
                            tree_mimic = Some(TreeMimic {
                                joint: m.joint.clone(),
                                multiplier: mult,
                                offset: off,
                            });
                        }
                        None => {
                            drive.dof = dofs.len();
                            dof_of_joint = Some(dofs.len());
                            let (damping, friction) = match &j.dynamics {
                                Some(d) => {
                                    let at = format!("joint \"{}\" <dynamics>", j.name);
                                    (
                                        check1(&at, "damping", d.damping)?,
                                        check1(&at, "friction", d.friction)?,
                                    )
                                }
                                None => (0.0, 0.0),
                            };
                            dofs.push(Dof {
                                joint: j.name.clone(),
                                kind,
                                continuous: j.joint_type == JointType::Continuous,
                                damping,
                                friction,
                                position_limits: (j.limit.upper > j.limit.lower
                                    && j.limit.lower.is_finite()
                                    && j.limit.upper.is_finite()
                                    && j.joint_type != JointType::Continuous)
                                    .then_some((j.limit.lower, j.limit.upper)),
                                velocity_limit: (j.limit.velocity > 0.0
                                    && j.limit.velocity.is_finite())
                                .then_some(j.limit.velocity),
                            });
                        }
                    }
                    bodies.push(Body {
                        link: j.child.clone(),
                        joint: j.name.clone(),
                        parent: parent_body,
                        kind,
                        rot,
                        pos,
                        axis,
                        drive,
                        inertia: Inertia10::default(),
                        frame: None,
                    });
                    place[c] = Some(LinkPlace {
                        body: Some(body),
                        on_base: false,
                        rot: IDENTITY,
                        pos: [0.0; 3],
                    });
                }
            }
            tree_joints.push(TreeJoint {
                name: j.name.clone(),
                kind: j.joint_type.name().into(),
                parent: j.parent.clone(),
                child: j.child.clone(),
                xyz,
                rpy,
                axis: axis_raw,
                dof: dof_of_joint,
                mimic: tree_mimic,
            });
        }
    }
    resolve_mimics(&mut bodies, &mimic_of, &u)?;

    // Inertia of every link, merged into its body.
    let mut links = Vec::with_capacity(u.links.len());
    for (li, link) in u.links.iter().enumerate() {
        let el = format!("link \"{}\" <inertial>", link.name);
        let ine = &link.inertial;
        let m = check1(&el, "mass", ine.mass)?;
        if m < 0.0 {
            return Err(Error::BadNumber {
                element: el,
                attribute: "mass",
                value: m.to_string(),
            });
        }
        let [ixx, ixy, ixz, iyy, iyz, izz] = ine.inertia;
        for (name, x) in [
            ("ixx", ixx),
            ("ixy", ixy),
            ("ixz", ixz),
            ("iyy", iyy),
            ("iyz", iyz),
            ("izz", izz),
        ] {
            check1(&format!("link \"{}\" <inertia>", link.name), name, x)?;
        }
        let xyz = check3(format!("{el} <origin>"), "xyz", &ine.origin.xyz)?;
        let rpy = check3(format!("{el} <origin>"), "rpy", &ine.origin.rpy)?;
        let rpy = snap_rpy(rpy, snap, &format!("{el} <origin>"), &mut near);
        let lp = place[li]
            .as_ref()
            .expect("every link is placed: one root and no cycle");
        if lp.body.is_some() || lp.on_base {
            // links welded to the world do not move: only moving ones must be rigid bodies
            if let Some(w) = super::inertia::check_physical(
                &link.name,
                &[[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]],
            )? {
                inertia_warnings.push(w);
            }
            let r = mat_mul(&lp.rot, &rpy_matrix(rpy));
            let c = {
                let v = mat_vec(&lp.rot, &xyz);
                [lp.pos[0] + v[0], lp.pos[1] + v[1], lp.pos[2] + v[2]]
            };
            let ic_local = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]];
            let ic = mat_mul(&mat_mul(&r, &ic_local), &transpose(&r));
            let part = Inertia10::from_com(m, c, ic);
            match (lp.body, floating_base.as_mut()) {
                (Some(b), _) => bodies[b].inertia = bodies[b].inertia.plus(&part),
                (None, Some(f)) => f.inertia = f.inertia.plus(&part),
                (None, None) => {}
            }
        }
        links.push(TreeLink {
            name: link.name.clone(),
            visuals: link.visuals.iter().map(visual).collect(),
            mass: m,
            com: xyz,
        });
    }
    if dofs.is_empty() && floating_base.is_none() {
        return Err(Error::Topology(format!(
            "robot \"{}\" has no moving joint (only fixed ones): there is no dynamic model to build",
            u.name
        )));
    }
    if bodies.len() > MAX_BODIES {
        return Err(Error::TooLarge {
            size: bodies.len(),
            limit: MAX_BODIES,
        });
    }
    check_masses(&bodies)?;
    let elements = super::loops::read(&xml)?;
    let loops = resolve_loops(&elements.loops, &link_index, &place)?;
    if let Some(f) = &floating_base {
        if !loops.is_empty() {
            return Err(Error::Topology(format!(
                "loop \"{}\": closed chains on a floating base are not supported (model the mechanism fixed)",
                loops[0].name
            )));
        }
        if f.inertia.m <= 0.0 && bodies.is_empty() {
            return Err(Error::Massless {
                joint: f.joint.clone().unwrap_or_else(|| "the free joint".into()),
                links: f.link.clone(),
            });
        }
        // the base's six velocity coordinates come first in the DOF order (Pinocchio's free-flyer)
        let base: Vec<Dof> = super::BASE_VELOCITY_NAMES
            .iter()
            .enumerate()
            .map(|(i, name)| Dof {
                joint: name.to_string(),
                kind: if i < 3 {
                    JointKind::Prismatic
                } else {
                    JointKind::Revolute
                },
                continuous: true,
                damping: 0.0,
                friction: 0.0,
                position_limits: None,
                velocity_limit: None,
            })
            .collect();
        dofs.splice(0..0, base);
        for b in &mut bodies {
            b.drive.dof += super::BASE_DOFS;
        }
        for j in &mut tree_joints {
            j.dof = j.dof.map(|d| d + super::BASE_DOFS);
        }
    }
    Ok(Robot {
        name: u.name.clone(),
        dofs,
        bodies,
        gravity,
        base_rot: crate::robot::mat3::IDENTITY,
        links,
        joints: tree_joints,
        loops,
        transmissions: elements.transmissions,
        near_right_angles: near,
        inertia_warnings,
        ignored,
        joint_terms: Default::default(),
        frame_approximations: Default::default(),
        floating: floating_base,
        root_link: u.links[root].name.clone(),
    })
}

/// Loop specs -> loops with anchors on bodies; every loop names two existing links on different bodies.
fn resolve_loops(
    specs: &[super::loops::LoopSpec],
    link_index: &HashMap<&str, usize>,
    place: &[Option<LinkPlace>],
) -> Result<Vec<Loop>> {
    let mut out: Vec<Loop> = Vec::new();
    for l in specs {
        let what = format!("loop \"{}\"", l.name);
        if out.iter().any(|o| o.name == l.name) {
            return Err(Error::DuplicateName {
                kind: "loop",
                name: l.name.clone(),
            });
        }
        let anchor = |role: &str, link: &str, xyz: Vec3, rpy: Vec3| -> Result<Anchor> {
            let li = link_index.get(link).ok_or_else(|| {
                Error::Topology(format!("{what}: {role} link \"{link}\" does not exist"))
            })?;
            let lp = place[*li].as_ref().expect("every link is placed");
            let v = mat_vec(&lp.rot, &xyz);
            Ok(Anchor {
                link: link.to_string(),
                body: lp.body,
                rot: mat_mul(&lp.rot, &rpy_matrix(rpy)),
                pos: [lp.pos[0] + v[0], lp.pos[1] + v[1], lp.pos[2] + v[2]],
            })
        };
        if l.link1 == l.link2 {
            return Err(Error::Topology(format!(
                "{what} connects link \"{}\" to itself: a loop joins two different links",
                l.link1
            )));
        }
        let a = anchor("link1", &l.link1, l.xyz1, l.rpy1)?;
        let b = anchor("link2", &l.link2, l.xyz2, l.rpy2)?;
        if a.body == b.body {
            return Err(Error::Topology(format!(
                "{what}: links \"{}\" and \"{}\" are welded together (fixed joints), so the loop closes nothing",
                l.link1, l.link2
            )));
        }
        let axis = match l.axis {
            Some(ax) => {
                let n = ax.iter().map(|x| x * x).sum::<f64>().sqrt();
                if n < ZERO_AXIS_TOL {
                    return Err(Error::BadNumber {
                        element: format!("{what} <axis>"),
                        attribute: "xyz",
                        value: "0 0 0 (the axis must not be zero)".into(),
                    });
                }
                ax.map(|x| x / n)
            }
            None => [0.0, 0.0, 1.0],
        };
        out.push(Loop {
            name: l.name.clone(),
            kind: l.kind,
            a,
            b,
            axis,
        });
    }
    Ok(out)
}

/// A mimic joint follows its mimicked joint (transitively): value = multiplier * q_dof + offset.
fn resolve_mimics(
    bodies: &mut [Body],
    mimic_of: &[(usize, String, f64, f64)],
    u: &RobotSpec,
) -> Result<()> {
    let by_name: HashMap<String, usize> = bodies
        .iter()
        .enumerate()
        .map(|(i, b)| (b.joint.clone(), i))
        .collect();
    let mimic: HashMap<usize, (&str, f64, f64)> = mimic_of
        .iter()
        .map(|(b, j, m, o)| (*b, (j.as_str(), *m, *o)))
        .collect();
    for &(b, _, _, _) in mimic_of {
        let (mut mult, mut off, mut cur) = (1.0, 0.0, b);
        for _ in 0..=bodies.len() {
            match mimic.get(&cur) {
                None => break,
                Some(&(target, m, o)) => {
                    let Some(&t) = by_name.get(target) else {
                        let what = if u.joints.iter().any(|j| j.name == target) {
                            "is not a moving joint"
                        } else {
                            "does not exist"
                        };
                        return Err(Error::Mimic {
                            joint: bodies[cur].joint.clone(),
                            reason: format!("joint \"{target}\" {what}"),
                        });
                    };
                    off += mult * o;
                    mult *= m;
                    cur = t;
                }
            }
        }
        if mimic.contains_key(&cur) {
            return Err(Error::Mimic {
                joint: bodies[b].joint.clone(),
                reason: "joints mimic each other in a cycle".into(),
            });
        }
        let dof = bodies[cur].drive.dof;
        bodies[b].drive = Drive {
            dof,
            multiplier: mult,
            offset: off,
        };
    }
    Ok(())
}

/// A joint whose whole moving subtree has no mass (and, for a revolute joint, no inertia) makes H singular.
/// Links carried by the bodies of the subtree moved by `joint` (depth-first order: descendants follow).
fn subtree_links(bodies: &[Body], joint: &str) -> Vec<String> {
    let Some(root) = bodies.iter().position(|b| b.joint == joint) else {
        return Vec::new();
    };
    let mut inside = vec![false; bodies.len()];
    inside[root] = true;
    let mut links = vec![bodies[root].link.clone()];
    for i in root + 1..bodies.len() {
        if bodies[i].parent.is_some_and(|p| inside[p]) {
            inside[i] = true;
            links.push(bodies[i].link.clone());
        }
    }
    links
}

fn check_masses(bodies: &[Body]) -> Result<()> {
    let mut sub: Vec<Inertia10> = bodies.iter().map(|b| b.inertia).collect();
    for i in (0..bodies.len()).rev() {
        if let Some(p) = bodies[i].parent {
            sub[p] = sub[p].plus(&sub[i]);
        }
    }
    for (b, s) in bodies.iter().zip(&sub) {
        let massless = match b.kind {
            JointKind::Prismatic => s.m == 0.0,
            JointKind::Revolute => s.is_zero(),
        };
        if massless {
            return Err(Error::Massless {
                joint: b.joint.clone(),
                links: subtree_links(bodies, &b.joint).join("\", \""),
            });
        }
    }
    Ok(())
}

fn visual(v: &VisualSpec) -> Visual {
    let (kind, size) = match &v.geometry {
        Geometry::Box { size } => ("box", size.to_vec()),
        Geometry::Cylinder { radius, length } => ("cylinder", vec![*radius, *length]),
        Geometry::Capsule { radius, length } => ("cylinder", vec![*radius, *length]),
        Geometry::Sphere { radius } => ("sphere", vec![*radius]),
        Geometry::Mesh { scale } => ("mesh", scale.map_or(vec![1.0, 1.0, 1.0], |s| s.to_vec())),
    };
    let finite = |a: [f64; 3]| a.map(|x| if x.is_finite() { x } else { 0.0 });
    Visual {
        kind: kind.into(),
        size: size
            .into_iter()
            .map(|x| if x.is_finite() { x } else { 0.0 })
            .collect(),
        xyz: finite(v.origin.xyz),
        rpy: finite(v.origin.rpy),
    }
}
