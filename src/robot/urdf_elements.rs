//! The URDF's elements as plain values, read from its XML tree: exactly what `urdf.rs` builds the robot from
//! (the robot's name; each link's inertial and visuals; each joint's type, origin, parent, child, axis, limit,
//! mimic and dynamics), with URDF's defaults. Collisions, materials, calibration, safety controllers and
//! simulator extensions do not enter the model and are not read. A value that cannot be read is an error naming
//! its line, element and attribute. Part of the URDF door: only `urdf.rs` calls it.
//!
//! The `version` attribute of `<robot>` (missing or malformed: 1.0) decides as URDF's versions do: from 1.1 an
//! `<origin>` may give its rotation as `quat_xyzw`; from 1.2 a `<limit>`'s missing bounds are infinite (and are
//! checked: no NaN, lower ≤ upper, nothing negative) and shapes' sizes must be positive.

use super::xml_tree::El;
use super::Vec3;
use crate::rules::error::{quoted, shorten, Error, Result};
use crate::rules::limits::MAX_QUOTED_CHARS;

/// A frame relative to another: translation, then roll-pitch-yaw (fixed axes x, y, z).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Pose {
    pub(super) xyz: Vec3,
    pub(super) rpy: Vec3,
}

/// A link's `<inertial>`; a link without one has no mass.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Inertial {
    pub(super) origin: Pose,
    pub(super) mass: f64,
    /// ixx, ixy, ixz, iyy, iyz, izz about the centre of mass, in the inertial frame.
    pub(super) inertia: [f64; 6],
}

/// A visual's shape.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Geometry {
    Box { size: Vec3 },
    Cylinder { radius: f64, length: f64 },
    Capsule { radius: f64, length: f64 },
    Sphere { radius: f64 },
    Mesh { scale: Option<Vec3> },
}

#[derive(Clone, Debug, PartialEq)]
pub(super) struct VisualSpec {
    pub(super) origin: Pose,
    pub(super) geometry: Geometry,
}

#[derive(Clone, Debug, PartialEq)]
pub(super) struct LinkSpec {
    pub(super) name: String,
    pub(super) inertial: Inertial,
    pub(super) visuals: Vec<VisualSpec>,
}

/// URDF's joint types: symdyn models the first four and a floating joint at the root.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum JointType {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
    Spherical,
}

impl JointType {
    const ALL: [JointType; 7] = [
        JointType::Revolute,
        JointType::Continuous,
        JointType::Prismatic,
        JointType::Fixed,
        JointType::Floating,
        JointType::Planar,
        JointType::Spherical,
    ];

    /// The name URDF writes in `type`.
    pub(super) fn name(self) -> &'static str {
        match self {
            JointType::Revolute => "revolute",
            JointType::Continuous => "continuous",
            JointType::Prismatic => "prismatic",
            JointType::Fixed => "fixed",
            JointType::Floating => "floating",
            JointType::Planar => "planar",
            JointType::Spherical => "spherical",
        }
    }
}

/// A joint's `<limit>` (all 0 without one).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Limit {
    pub(super) lower: f64,
    pub(super) upper: f64,
    pub(super) velocity: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub(super) struct MimicSpec {
    pub(super) joint: String,
    pub(super) multiplier: Option<f64>,
    pub(super) offset: Option<f64>,
}

/// A joint's `<dynamics>`: viscous and Coulomb friction coefficients (each 0 when not given).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Dynamics {
    pub(super) damping: f64,
    pub(super) friction: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub(super) struct JointSpec {
    pub(super) name: String,
    pub(super) joint_type: JointType,
    pub(super) origin: Pose,
    pub(super) parent: String,
    pub(super) child: String,
    /// (1, 0, 0) when not given.
    pub(super) axis: Vec3,
    pub(super) limit: Limit,
    pub(super) mimic: Option<MimicSpec>,
    pub(super) dynamics: Option<Dynamics>,
}

#[derive(Clone, Debug, PartialEq)]
pub(super) struct RobotSpec {
    /// Empty when not given.
    pub(super) name: String,
    pub(super) links: Vec<LinkSpec>,
    pub(super) joints: Vec<JointSpec>,
}

/// URDF's version, (major, minor).
type Version = (u32, u32);

/// Where a value is, for messages: the link or joint it belongs to (`joint "j"`, its element `joint`), none at
/// the robot level.
pub(super) struct Place<'a> {
    pub(super) owner: &'a str,
    pub(super) owner_tag: &'a str,
}

impl Place<'_> {
    const ROBOT: Place<'static> = Place {
        owner: "",
        owner_tag: "",
    };

    /// `joint "j" <tag>`, `joint "j"` for the joint's own element, `<tag>` at the robot level.
    fn of(&self, tag: &str) -> String {
        if self.owner.is_empty() {
            format!("<{}>", shorten(tag, MAX_QUOTED_CHARS))
        } else if tag == self.owner_tag {
            self.owner.to_string()
        } else {
            format!("{} <{}>", self.owner, shorten(tag, MAX_QUOTED_CHARS))
        }
    }

    pub(super) fn error(&self, el: &El, what: std::fmt::Arguments) -> Error {
        Error::Xml(format!("line {}: {}: {what}", el.line, self.of(&el.name)))
    }

    /// The attribute `a` of `el`, which must be there.
    fn required<'e>(&self, el: &'e El, a: &str) -> Result<&'e str> {
        el.attr(a)
            .ok_or_else(|| self.error(el, format_args!("attribute {a} is missing")))
    }

    /// The child `tag` of `el`, at most one (None when there is none).
    fn single<'e>(&self, el: &'e El, tag: &str) -> Result<Option<&'e El>> {
        let mut found = el.children.iter().filter(|c| c.name == tag);
        let first = found.next();
        match (first, found.next()) {
            (Some(a), Some(b)) => Err(Error::Xml(format!(
                "line {}: {}: a second <{tag}> (the first is at line {}); one is allowed",
                b.line,
                self.of(&el.name),
                a.line
            ))),
            _ => Ok(first),
        }
    }

    /// The child `tag` of `el`, exactly one.
    fn one<'e>(&self, el: &'e El, tag: &str) -> Result<&'e El> {
        self.single(el, tag)?
            .ok_or_else(|| self.error(el, format_args!("element <{tag}> is missing")))
    }

    /// The attribute `a` of `el` as one number (surrounding whitespace allowed), None when it is not there.
    fn number(&self, el: &El, a: &str) -> Result<Option<f64>> {
        el.attr(a)
            .map(|v| {
                v.trim().parse::<f64>().map_err(|_| {
                    self.error(
                        el,
                        format_args!("attribute {a}: {} is not a number", quoted(v)),
                    )
                })
            })
            .transpose()
    }

    /// The attribute `a` of `el` as one number, which must be there.
    fn required_number(&self, el: &El, a: &str) -> Result<f64> {
        self.required(el, a)?;
        Ok(self.number(el, a)?.unwrap_or_default())
    }

    /// The attribute `a` of `el` as exactly `N` numbers separated by whitespace, None when it is not there.
    pub(super) fn numbers<const N: usize>(&self, el: &El, a: &str) -> Result<Option<[f64; N]>> {
        let Some(v) = el.attr(a) else {
            return Ok(None);
        };
        let mut out = [0.0; N];
        let mut count = 0;
        for word in v.split_whitespace() {
            let x = word.parse::<f64>().map_err(|_| {
                self.error(
                    el,
                    format_args!(
                        "attribute {a}: {} is not a number (in {})",
                        quoted(word),
                        quoted(v)
                    ),
                )
            })?;
            if count < N {
                out[count] = x;
            }
            count += 1;
        }
        if count != N {
            return Err(self.error(
                el,
                format_args!(
                    "attribute {a}: cannot read {} numbers from {} ({count} found)",
                    ["one", "two", "three", "four"].get(N - 1).unwrap_or(&"the"),
                    quoted(v)
                ),
            ));
        }
        Ok(Some(out))
    }

    /// `<origin xyz= rpy=>` (each 0 when not given; from URDF 1.1 the rotation may be `quat_xyzw`).
    fn pose(&self, el: Option<&El>, version: Version) -> Result<Pose> {
        let Some(el) = el else {
            return Ok(Pose::default());
        };
        let xyz = self.numbers::<3>(el, "xyz")?.unwrap_or_default();
        let mut rpy = self.numbers::<3>(el, "rpy")?;
        if version >= (1, 1) {
            if let Some(q) = self.numbers::<4>(el, "quat_xyzw")? {
                if rpy.is_some() {
                    return Err(self.error(
                        el,
                        format_args!("both rpy and quat_xyzw give the rotation; give one"),
                    ));
                }
                rpy = Some(quaternion_rpy(q).ok_or_else(|| {
                    self.error(
                        el,
                        format_args!(
                            "attribute quat_xyzw: \"{} {} {} {}\" is not a rotation (four finite numbers, not all 0)",
                            q[0], q[1], q[2], q[3]
                        ),
                    )
                })?);
            }
        }
        Ok(Pose {
            xyz,
            rpy: rpy.unwrap_or_default(),
        })
    }
}

/// Roll, pitch and yaw of the unit quaternion along (x, y, z, w), as urdfdom computes them (near a pitch of
/// ±pi/2, roll is 0 and yaw takes the whole rotation about z). None for a non-finite or zero quaternion.
fn quaternion_rpy([x, y, z, w]: [f64; 4]) -> Option<Vec3> {
    let n = (x * x + y * y + z * z + w * w).sqrt();
    if !n.is_finite() || n == 0.0 {
        return None;
    }
    let (x, y, z, w) = (x / n, y / n, z / n, w / n);
    let sin_pitch = -2.0 * (x * z - w * y);
    let half_pi = std::f64::consts::FRAC_PI_2;
    Some(if sin_pitch <= -0.99999 {
        [0.0, -half_pi, 2.0 * x.atan2(-y)]
    } else if sin_pitch >= 0.99999 {
        [0.0, half_pi, 2.0 * (-x).atan2(y)]
    } else {
        [
            (2.0 * (y * z + w * x)).atan2(w * w - x * x - y * y + z * z),
            sin_pitch.asin(),
            (2.0 * (x * y + w * z)).atan2(w * w + x * x - y * y - z * z),
        ]
    })
}

/// The `version` of `<robot>`: "major.minor"; missing or malformed, 1.0.
fn version(robot: &El) -> Version {
    robot
        .attr("version")
        .and_then(|v| {
            let (major, minor) = v.trim().split_once('.')?;
            Some((major.parse().ok()?, minor.parse().ok()?))
        })
        .unwrap_or((1, 0))
}

fn inertial(p: &Place, link: &El, version: Version) -> Result<Inertial> {
    let Some(el) = p.single(link, "inertial")? else {
        return Ok(Inertial::default());
    };
    let origin = p.pose(p.single(el, "origin")?, version)?;
    let mass = p.required_number(p.one(el, "mass")?, "value")?;
    let i = p.one(el, "inertia")?;
    let mut inertia = [0.0; 6];
    for (x, a) in inertia
        .iter_mut()
        .zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"])
    {
        *x = p.required_number(i, a)?;
    }
    Ok(Inertial {
        origin,
        mass,
        inertia,
    })
}

/// From URDF 1.2, a shape's sizes are positive and finite.
fn positive(p: &Place, el: &El, a: &str, xs: &[f64], version: Version) -> Result<()> {
    if version >= (1, 2) && !xs.iter().all(|x| x.is_finite() && *x > 0.0) {
        let v = el.attr(a).unwrap_or("");
        return Err(p.error(
            el,
            format_args!(
                "attribute {a}: {} is not positive and finite (URDF 1.2)",
                quoted(v)
            ),
        ));
    }
    Ok(())
}

fn geometry(p: &Place, visual: &El, version: Version) -> Result<Geometry> {
    let g = p.one(visual, "geometry")?;
    let shape = match g.children.as_slice() {
        [] => return Err(p.error(g, format_args!("no shape in it"))),
        [s] => s,
        [a, b, ..] => {
            return Err(p.error(
                g,
                format_args!(
                    "two shapes in it, <{}> and <{}> (line {}); one is allowed",
                    shorten(&a.name, MAX_QUOTED_CHARS),
                    shorten(&b.name, MAX_QUOTED_CHARS),
                    b.line
                ),
            ))
        }
    };
    let one = |a: &str| -> Result<f64> {
        let x = p.required_number(shape, a)?;
        positive(p, shape, a, &[x], version)?;
        Ok(x)
    };
    Ok(match shape.name.as_str() {
        "box" => {
            p.required(shape, "size")?;
            let size = p.numbers::<3>(shape, "size")?.unwrap_or_default();
            positive(p, shape, "size", &size, version)?;
            Geometry::Box { size }
        }
        "cylinder" => Geometry::Cylinder {
            radius: one("radius")?,
            length: one("length")?,
        },
        "capsule" => Geometry::Capsule {
            radius: one("radius")?,
            length: one("length")?,
        },
        "sphere" => Geometry::Sphere {
            radius: one("radius")?,
        },
        "mesh" => {
            p.required(shape, "filename")?;
            Geometry::Mesh {
                scale: p.numbers::<3>(shape, "scale")?,
            }
        }
        other => {
            return Err(p.error(
                g,
                format_args!(
                    "<{}> is not a shape (box, cylinder, capsule, sphere or mesh)",
                    shorten(other, MAX_QUOTED_CHARS)
                ),
            ))
        }
    })
}

fn link(el: &El, version: Version) -> Result<LinkSpec> {
    let name = Place::ROBOT.required(el, "name")?;
    let owner = format!("link {}", quoted(name));
    let p = Place {
        owner: &owner,
        owner_tag: "link",
    };
    let inertial = inertial(&p, el, version)?;
    let visuals = el
        .children_named("visual")
        .map(|v| {
            Ok(VisualSpec {
                origin: p.pose(p.single(v, "origin")?, version)?,
                geometry: geometry(&p, v, version)?,
            })
        })
        .collect::<Result<_>>()?;
    Ok(LinkSpec {
        name: name.to_string(),
        inertial,
        visuals,
    })
}

/// `<limit>`: before URDF 1.2 lower, upper and effort default to 0 and velocity must be given; from 1.2 a
/// missing bound is infinite, and the bounds are checked.
fn limit(p: &Place, joint: &El, version: Version) -> Result<Limit> {
    let Some(el) = p.single(joint, "limit")? else {
        return Ok(Limit::default());
    };
    if version < (1, 2) {
        p.number(el, "effort")?;
        return Ok(Limit {
            lower: p.number(el, "lower")?.unwrap_or(0.0),
            upper: p.number(el, "upper")?.unwrap_or(0.0),
            velocity: p.required_number(el, "velocity")?,
        });
    }
    let checked = |a: &str| -> Result<Option<f64>> {
        let x = p.number(el, a)?;
        if x.is_some_and(f64::is_nan) {
            return Err(p.error(el, format_args!("attribute {a} is NaN")));
        }
        Ok(x)
    };
    let (lower, upper) = (checked("lower")?, checked("upper")?);
    if let (Some(l), Some(u)) = (lower, upper) {
        if u < l {
            return Err(p.error(el, format_args!("upper {u} is below lower {l} (URDF 1.2)")));
        }
    }
    let mut velocity = f64::INFINITY;
    for a in ["effort", "velocity", "acceleration", "deceleration", "jerk"] {
        if let Some(x) = checked(a)? {
            if x < 0.0 {
                return Err(p.error(
                    el,
                    format_args!("attribute {a}: {x} is negative (URDF 1.2)"),
                ));
            }
            if a == "velocity" {
                velocity = x;
            }
        }
    }
    Ok(Limit {
        lower: lower.unwrap_or(f64::NEG_INFINITY),
        upper: upper.unwrap_or(f64::INFINITY),
        velocity,
    })
}

fn joint(el: &El, version: Version) -> Result<JointSpec> {
    let name = Place::ROBOT.required(el, "name")?;
    let owner = format!("joint {}", quoted(name));
    let p = Place {
        owner: &owner,
        owner_tag: "joint",
    };
    let kind = p.required(el, "type")?;
    let Some(joint_type) = JointType::ALL.into_iter().find(|t| t.name() == kind) else {
        return Err(Error::Unsupported {
            joint: name.to_string(),
            kind: format!("{} (unknown joint type, line {})", quoted(kind), el.line),
        });
    };
    let origin = p.pose(p.single(el, "origin")?, version)?;
    let parent = p.required(p.one(el, "parent")?, "link")?.to_string();
    let child = p.required(p.one(el, "child")?, "link")?.to_string();
    let axis = match p.single(el, "axis")? {
        Some(a) => {
            p.required(a, "xyz")?;
            p.numbers::<3>(a, "xyz")?.unwrap_or_default()
        }
        None => [1.0, 0.0, 0.0],
    };
    let limit = limit(&p, el, version)?;
    let mimic = p
        .single(el, "mimic")?
        .map(|m| {
            Ok::<_, Error>(MimicSpec {
                joint: p.required(m, "joint")?.to_string(),
                multiplier: p.number(m, "multiplier")?,
                offset: p.number(m, "offset")?,
            })
        })
        .transpose()?;
    let dynamics = p
        .single(el, "dynamics")?
        .map(|d| {
            Ok::<_, Error>(Dynamics {
                damping: p.number(d, "damping")?.unwrap_or(0.0),
                friction: p.number(d, "friction")?.unwrap_or(0.0),
            })
        })
        .transpose()?;
    Ok(JointSpec {
        name: name.to_string(),
        joint_type,
        origin,
        parent,
        child,
        axis,
        limit,
        mimic,
        dynamics,
    })
}

/// The links and joints of `robot` (the root element, which must be `<robot>`), in document order.
pub(super) fn read(robot: &El) -> Result<RobotSpec> {
    if robot.name != "robot" {
        return Err(Error::Xml(format!(
            "line {}: the root element is <{}>, not <robot>",
            robot.line,
            shorten(&robot.name, MAX_QUOTED_CHARS)
        )));
    }
    let version = version(robot);
    Ok(RobotSpec {
        name: robot.attr("name").unwrap_or("").to_string(),
        links: robot
            .children_named("link")
            .map(|l| link(l, version))
            .collect::<Result<_>>()?,
        joints: robot
            .children_named("joint")
            .map(|j| joint(j, version))
            .collect::<Result<_>>()?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_text(text: &str) -> Result<RobotSpec> {
        read(&super::super::xml_tree::parse(text)?)
    }

    /// A robot with `link` (after a link "base") and a revolute joint "j" from base to "arm" holding `joint`,
    /// each on its own line: line 1 `<robot ...>`, line 2 base, line 3 the link, line 4 the joint.
    fn robot(attrs: &str, link: &str, joint: &str) -> String {
        format!(
            "<robot{attrs}>\n<link name=\"base\"/>\n<link name=\"arm\">{link}</link>\n<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>{joint}</joint>\n</robot>\n"
        )
    }

    fn message(r: Result<RobotSpec>) -> String {
        r.expect_err("refused").to_string()
    }

    #[test]
    fn what_is_not_written_takes_urdfs_defaults() {
        let u = read_text(&robot("", "", "")).expect("reads");
        assert_eq!(u.name, "");
        assert_eq!(u.links.len(), 2);
        // no <inertial>: no mass, no inertia, frame at the link's
        assert_eq!(u.links[1].inertial, Inertial::default());
        assert_eq!(u.links[1].inertial.mass, 0.0);
        assert!(u.links[1].visuals.is_empty());
        let j = &u.joints[0];
        assert_eq!((j.parent.as_str(), j.child.as_str()), ("base", "arm"));
        assert_eq!(j.joint_type, JointType::Revolute);
        assert_eq!(j.origin, Pose::default());
        assert_eq!(j.axis, [1.0, 0.0, 0.0]);
        assert_eq!(j.limit, Limit::default());
        assert_eq!((j.mimic.clone(), j.dynamics), (None, None));
        // an <origin> with one of its two attributes, <dynamics> and <mimic> with only what they need
        let u = read_text(&robot(
            " name=\"r\"",
            "<inertial><origin rpy=\"0 0 1\"/><mass value=\"2\"/><inertia ixx=\"1\" ixy=\"2\" ixz=\"3\" iyy=\"4\" iyz=\"5\" izz=\"6\"/></inertial><visual><geometry><mesh filename=\"m.stl\"/></geometry></visual>",
            "<origin xyz=\"1 2 3\"/><dynamics damping=\"0.5\"/><mimic joint=\"k\"/><limit velocity=\"3\"/>",
        ))
        .expect("reads");
        assert_eq!(u.name, "r");
        let i = u.links[1].inertial;
        assert_eq!(
            i.origin,
            Pose {
                xyz: [0.0; 3],
                rpy: [0.0, 0.0, 1.0]
            }
        );
        assert_eq!((i.mass, i.inertia), (2.0, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]));
        assert_eq!(
            u.links[1].visuals[0].geometry,
            Geometry::Mesh { scale: None }
        );
        assert_eq!(u.links[1].visuals[0].origin, Pose::default());
        let j = &u.joints[0];
        assert_eq!(
            j.origin,
            Pose {
                xyz: [1.0, 2.0, 3.0],
                rpy: [0.0; 3]
            }
        );
        assert_eq!(
            j.dynamics,
            Some(Dynamics {
                damping: 0.5,
                friction: 0.0
            })
        );
        let m = j.mimic.clone().expect("mimic");
        assert_eq!(
            (m.joint.as_str(), m.multiplier, m.offset),
            ("k", None, None)
        );
        assert_eq!(
            j.limit,
            Limit {
                lower: 0.0,
                upper: 0.0,
                velocity: 3.0
            }
        );
    }

    #[test]
    fn numbers_may_have_whitespace_around_and_between() {
        let u = read_text(&robot(
            "",
            "<inertial><mass value=\"  2.5 \"/><inertia ixx=\"1e-3\" ixy=\"+0\" ixz=\"-0\" iyy=\".5\" iyz=\"5.\" izz=\" 1 \"/></inertial>",
            "<origin xyz=\" 1\t 2   3 \" rpy=\"0\n0 0.25\"/>",
        ))
        .expect("reads");
        let i = u.links[1].inertial;
        assert_eq!(i.mass, 2.5);
        assert_eq!(i.inertia, [0.001, 0.0, 0.0, 0.5, 5.0, 1.0]);
        assert_eq!(u.joints[0].origin.xyz, [1.0, 2.0, 3.0]);
        assert_eq!(u.joints[0].origin.rpy, [0.0, 0.0, 0.25]);
    }

    #[test]
    fn a_missing_required_attribute_or_element_names_its_line_and_element() {
        // before URDF 1.2 a <limit> must give its velocity
        let msg = message(read_text(&robot(
            "",
            "",
            "<limit lower=\"-1\" upper=\"1\"/>",
        )));
        assert_eq!(
            msg,
            "malformed URDF: line 4: joint \"j\" <limit>: attribute velocity is missing"
        );
        let msg = message(read_text(&robot(
            "",
            "<inertial><mass value=\"1\"/></inertial>",
            "",
        )));
        assert_eq!(
            msg,
            "malformed URDF: line 3: link \"arm\" <inertial>: element <inertia> is missing"
        );
        let text = robot("", "", "").replace("<parent link=\"base\"/>", "");
        assert_eq!(
            message(read_text(&text)),
            "malformed URDF: line 4: joint \"j\": element <parent> is missing"
        );
        let text = robot("", "", "").replace("<link name=\"base\"/>", "<link/>");
        assert_eq!(
            message(read_text(&text)),
            "malformed URDF: line 2: <link>: attribute name is missing"
        );
        let text = robot("", "", "").replace(" type=\"revolute\"", "");
        assert_eq!(
            message(read_text(&text)),
            "malformed URDF: line 4: joint \"j\": attribute type is missing"
        );
    }

    #[test]
    fn a_bad_number_names_its_line_element_and_attribute() {
        let msg = message(read_text(&robot(
            "",
            "\n<inertial><mass value=\"1.5kg\"/></inertial>",
            "",
        )));
        // the link opens on line 3, its <mass> is on line 4
        assert_eq!(
            msg,
            "malformed URDF: line 4: link \"arm\" <mass>: attribute value: \"1.5kg\" is not a number"
        );
        let msg = message(read_text(&robot("", "", "<axis xyz=\"0 one 0\"/>")));
        assert_eq!(
            msg,
            "malformed URDF: line 4: joint \"j\" <axis>: attribute xyz: \"one\" is not a number (in \"0 one 0\")"
        );
        let msg = message(read_text(&robot("", "", "<origin rpy=\"0 0\"/>")));
        assert_eq!(
            msg,
            "malformed URDF: line 4: joint \"j\" <origin>: attribute rpy: cannot read three numbers from \"0 0\" (2 found)"
        );
        // NaN and infinities are numbers here (`urdf.rs` refuses them where they do not belong)
        let u = read_text(&robot("", "", "<origin xyz=\"nan inf -inf\"/>")).expect("reads");
        let xyz = u.joints[0].origin.xyz;
        assert!(xyz[0].is_nan() && xyz[1] == f64::INFINITY && xyz[2] == f64::NEG_INFINITY);
    }

    #[test]
    fn joint_types_are_urdfs_names_and_others_are_unknown() {
        for t in JointType::ALL {
            let text = robot("", "", "").replace("revolute", t.name());
            assert_eq!(read_text(&text).expect("reads").joints[0].joint_type, t);
        }
        let text = robot("", "", "").replace("revolute", "Revolute");
        match read_text(&text) {
            Err(Error::Unsupported { joint, kind }) => {
                assert_eq!(joint, "j");
                assert_eq!(kind, "\"Revolute\" (unknown joint type, line 4)");
            }
            other => panic!("expected an unknown type, got {other:?}"),
        }
    }

    #[test]
    fn single_elements_appear_once() {
        let msg = message(read_text(&robot(
            "",
            "",
            "<origin xyz=\"1 0 0\"/>\n<origin xyz=\"2 0 0\"/>",
        )));
        assert_eq!(
            msg,
            "malformed URDF: line 5: joint \"j\": a second <origin> (the first is at line 4); one is allowed"
        );
    }

    #[test]
    fn shapes() {
        let visual =
            |g: &str| format!("<visual><origin xyz=\"0 0 1\"/><geometry>{g}</geometry></visual>");
        let shape = |g: &str| {
            read_text(&robot("", &visual(g), "")).map(|u| u.links[1].visuals[0].geometry.clone())
        };
        assert_eq!(
            shape("<box size=\"1 2 3\"/>").unwrap(),
            Geometry::Box {
                size: [1.0, 2.0, 3.0]
            }
        );
        assert_eq!(
            shape("<cylinder radius=\"1\" length=\"2\"/>").unwrap(),
            Geometry::Cylinder {
                radius: 1.0,
                length: 2.0
            }
        );
        assert_eq!(
            shape("<capsule radius=\"1\" length=\"2\"/>").unwrap(),
            Geometry::Capsule {
                radius: 1.0,
                length: 2.0
            }
        );
        assert_eq!(
            shape("<sphere radius=\"0.5\"/>").unwrap(),
            Geometry::Sphere { radius: 0.5 }
        );
        assert_eq!(
            shape("<mesh filename=\"a.dae\" scale=\"1 1 2\"/>").unwrap(),
            Geometry::Mesh {
                scale: Some([1.0, 1.0, 2.0])
            }
        );
        let msg = shape("<heightmap/>").unwrap_err().to_string();
        assert!(
            msg.contains("line 3: link \"arm\" <geometry>: <heightmap> is not a shape"),
            "{msg}"
        );
        let msg = shape("").unwrap_err().to_string();
        assert!(
            msg.contains("line 3: link \"arm\" <geometry>: no shape in it"),
            "{msg}"
        );
        let msg = shape("<box size=\"1 1 1\"/><sphere radius=\"1\"/>")
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("two shapes in it, <box> and <sphere>"),
            "{msg}"
        );
        let msg = shape("<cylinder radius=\"1\"/>").unwrap_err().to_string();
        assert!(
            msg.contains("<cylinder>: attribute length is missing"),
            "{msg}"
        );
    }

    #[test]
    fn the_root_must_be_robot() {
        let text = robot("", "", "").replace("robot", "model");
        assert_eq!(
            message(read_text(&text)),
            "malformed URDF: line 1: the root element is <model>, not <robot>"
        );
    }

    #[test]
    fn quaternions_from_urdf_1_1() {
        // the rotation by pi/2 about z: (x, y, z, w) = (0, 0, sin pi/4, cos pi/4)
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let origin = format!("<origin quat_xyzw=\"0 0 {s} {s}\"/>");
        let rpy =
            |attrs: &str| read_text(&robot(attrs, "", &origin)).map(|u| u.joints[0].origin.rpy);
        let r = rpy(" version=\"1.1\"").expect("reads");
        let half_pi = std::f64::consts::FRAC_PI_2;
        assert!(
            r[0].abs() < 1e-15 && r[1].abs() < 1e-15 && (r[2] - half_pi).abs() < 1e-15,
            "{r:?}"
        );
        // the same unnormalised (scaled by 2)
        let origin2 = format!("<origin quat_xyzw=\"0 0 {} {}\"/>", 2.0 * s, 2.0 * s);
        let r2 = read_text(&robot(" version=\"1.1\"", "", &origin2))
            .unwrap()
            .joints[0]
            .origin
            .rpy;
        assert!((r2[2] - half_pi).abs() < 1e-15, "{r2:?}");
        // before 1.1 (and for a version that does not read as major.minor) quat_xyzw is not URDF: ignored
        assert_eq!(rpy("").expect("reads"), [0.0; 3]);
        assert_eq!(rpy(" version=\"v1.1\"").expect("reads"), [0.0; 3]);
        // pitch pi/2 (about y): sin(pitch) = 2 w y = 1, so roll is 0 and yaw 2 atan2(-x, y) = 0
        let origin = format!("<origin quat_xyzw=\"0 {s} 0 {s}\"/>");
        let r = read_text(&robot(" version=\"1.1\"", "", &origin))
            .unwrap()
            .joints[0]
            .origin
            .rpy;
        assert!(
            r[0] == 0.0 && (r[1] - half_pi).abs() < 1e-15 && r[2].abs() < 1e-15,
            "{r:?}"
        );
        let both = "<origin rpy=\"0 0 1\" quat_xyzw=\"0 0 0 1\"/>";
        let msg = message(read_text(&robot(" version=\"1.1\"", "", both)));
        assert!(
            msg.contains("line 4: joint \"j\" <origin>: both rpy and quat_xyzw"),
            "{msg}"
        );
        let zero = "<origin quat_xyzw=\"0 0 0 0\"/>";
        let msg = message(read_text(&robot(" version=\"1.1\"", "", zero)));
        assert!(
            msg.contains("quat_xyzw: \"0 0 0 0\" is not a rotation"),
            "{msg}"
        );
    }

    #[test]
    fn limits_from_urdf_1_2() {
        let limit =
            |l: &str| read_text(&robot(" version=\" 1.2 \"", "", l)).map(|u| u.joints[0].limit);
        // missing bounds are infinite, velocity need not be given
        assert_eq!(
            limit("<limit effort=\"1\"/>").unwrap(),
            Limit {
                lower: f64::NEG_INFINITY,
                upper: f64::INFINITY,
                velocity: f64::INFINITY
            }
        );
        assert_eq!(
            limit("<limit lower=\"-1\" upper=\"2\" velocity=\"3\"/>").unwrap(),
            Limit {
                lower: -1.0,
                upper: 2.0,
                velocity: 3.0
            }
        );
        let msg = limit("<limit lower=\"1\" upper=\"-1\"/>")
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("line 4: joint \"j\" <limit>: upper -1 is below lower 1"),
            "{msg}"
        );
        let msg = limit("<limit velocity=\"-2\"/>").unwrap_err().to_string();
        assert!(msg.contains("attribute velocity: -2 is negative"), "{msg}");
        let msg = limit("<limit jerk=\"-2\"/>").unwrap_err().to_string();
        assert!(msg.contains("attribute jerk: -2 is negative"), "{msg}");
        let msg = limit("<limit lower=\"nan\"/>").unwrap_err().to_string();
        assert!(msg.contains("attribute lower is NaN"), "{msg}");
        // before 1.2, jerk is not URDF (not read) and velocity is required
        let old = read_text(&robot("", "", "<limit jerk=\"-2\" velocity=\"1\"/>")).unwrap();
        assert_eq!(
            old.joints[0].limit,
            Limit {
                lower: 0.0,
                upper: 0.0,
                velocity: 1.0
            }
        );
        // and shapes' sizes are positive from 1.2 only
        let zero = "<visual><geometry><sphere radius=\"0\"/></geometry></visual>";
        let msg = message(read_text(&robot(" version=\"1.2\"", zero, "")));
        assert!(
            msg.contains("line 3: link \"arm\" <sphere>: attribute radius: \"0\" is not positive"),
            "{msg}"
        );
        assert!(read_text(&robot("", zero, "")).is_ok());
    }
}
