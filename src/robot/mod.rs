//! The robot as symdyn sees it: moving bodies in a tree, each attached by one revolute or prismatic joint,
//! fixed joints already merged, inertial parameters about the body frame, gravity.

pub mod bundled;
pub mod frames;
pub mod inertia;
pub mod loops;
pub mod mat3;
pub mod urdf;
mod urdf_elements;
mod urdf_text;
mod xml_tree;

pub use inertia::Inertia10;
use serde::Serialize;

pub type Mat3 = [[f64; 3]; 3];
pub type Vec3 = [f64; 3];

/// How a joint moves its body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum JointKind {
    Revolute,
    Prismatic,
}

/// How a loop-closing joint constrains its two anchor frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LoopKind {
    /// The anchor points coincide (3 rows).
    Spherical,
    /// The anchor points coincide and the axes agree (5 rows).
    Revolute,
    /// The anchor frames agree (6 rows).
    Fixed,
}

/// An anchor frame fixed on a body (or on the world, the root link's frame): pose in the body frame.
#[derive(Clone, Debug, Serialize)]
pub struct Anchor {
    pub link: String,
    pub body: Option<usize>,
    pub rot: Mat3,
    pub pos: Vec3,
}

/// A loop-closing joint between two anchors.
#[derive(Clone, Debug, Serialize)]
pub struct Loop {
    pub name: String,
    pub kind: LoopKind,
    pub a: Anchor,
    pub b: Anchor,
    /// Unit axis in the anchor-a frame (revolute).
    pub axis: Vec3,
}

/// Which DOF drives a joint: joint value = multiplier * q_dof + offset (1 and 0 unless the joint is a mimic).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Drive {
    pub dof: usize,
    pub multiplier: f64,
    pub offset: f64,
}

/// One moving body: a link whose parent joint moves, with every link welded to it by fixed joints merged in.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Body {
    /// Name of the link that carries the body frame.
    pub link: String,
    /// Name of the moving joint.
    pub joint: String,
    /// Index of the parent body, None when the parent is the fixed world (the root and what is welded to it).
    pub parent: Option<usize>,
    pub kind: JointKind,
    /// Body frame at joint value 0 in the parent body frame (the URDF joint frame, or symdyn's internal frame
    /// after `frames::internal`): rotation and position.
    pub rot: Mat3,
    pub pos: Vec3,
    /// Unit joint axis in the joint frame.
    pub axis: Vec3,
    pub drive: Drive,
    /// Inertial parameters about the body frame origin, in body axes (merged links included).
    pub inertia: Inertia10,
    /// When the body frame is symdyn's internal frame: where it sits in the URDF frame, and the URDF frame's
    /// parameters (what a symbolic model's parameters mean). None: the body frame is the URDF's.
    pub frame: Option<frames::FrameChange>,
}

/// A degree of freedom: a moving, non-mimic joint.
#[derive(Clone, Debug, Serialize)]
pub struct Dof {
    pub joint: String,
    pub kind: JointKind,
    /// Continuous (unlimited revolute) joint.
    pub continuous: bool,
    /// The URDF's `<dynamics damping= friction=>`: viscous and Coulomb friction coefficients (0 if absent).
    pub damping: f64,
    pub friction: f64,
    /// The URDF's `<limit lower= upper=>` where it bounds the joint, and `velocity=` where positive.
    pub position_limits: Option<(f64, f64)>,
    pub velocity_limit: Option<f64>,
}

/// Which joint-space terms each DOF's force adds to the rigid-body dynamics:
/// P_j += Ia_j q''_j + Fv_j q'_j + Fc_j sgn(q'_j) + Fo_j (motor inertia, viscous, Coulomb and offset friction).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct JointTerms {
    pub armature: bool,
    pub viscous: bool,
    pub coulomb: bool,
    pub offset: bool,
}

impl JointTerms {
    /// The parameter name prefixes, in the order each DOF's terms are listed.
    pub const NAMES: [&'static str; 4] = ["Ia", "Fv", "Fc", "Fo"];
    /// The words of `--friction` (and JS `friction`), for Fv, Fc and Fo.
    pub const FRICTION_WORDS: [&'static str; 3] = ["viscous", "coulomb", "offset"];

    /// The kinds present (indices into `NAMES`).
    pub fn kinds(&self) -> Vec<usize> {
        [self.armature, self.viscous, self.coulomb, self.offset]
            .iter()
            .enumerate()
            .filter(|(_, &on)| on)
            .map(|(k, _)| k)
            .collect()
    }

    pub fn is_empty(&self) -> bool {
        self.kinds().is_empty()
    }

    /// Sets the friction kinds from their words (`none` alone clears them); an unknown or repeated word is
    /// an error naming it.
    pub fn set_friction<S: AsRef<str>>(&mut self, words: &[S]) -> Result<(), String> {
        self.viscous = false;
        self.coulomb = false;
        self.offset = false;
        let words: Vec<&str> = words.iter().map(|w| w.as_ref().trim()).collect();
        if words == ["none"] || words.is_empty() {
            return Ok(());
        }
        for w in &words {
            let slot = match *w {
                "viscous" => &mut self.viscous,
                "coulomb" => &mut self.coulomb,
                "offset" => &mut self.offset,
                "none" => return Err("friction term \"none\" stands alone (no friction), not in a list".into()),
                "" => return Err("an empty friction term (a list's entries are separated by single commas)".into()),
                other => {
                    return Err(format!(
                        "unknown friction term \"{}\" (expected any of viscous, coulomb, offset, or none)",
                        other.escape_debug()
                    ))
                }
            };
            if std::mem::replace(slot, true) {
                return Err(format!("friction term \"{w}\" is given twice"));
            }
        }
        Ok(())
    }
}

/// One joint-space parameter of a robot with joint terms: its DOF, kind (index into `JointTerms::NAMES`), name
/// (`Fv2`) and value (from the URDF's `<dynamics>`; motor inertia and offset 0).
#[derive(Clone, Debug, PartialEq)]
pub struct JointParam {
    pub dof: usize,
    pub kind: usize,
    pub name: String,
    pub value: f64,
}

/// A URDF joint as declared, for drawing and for the page's tree view.
#[derive(Clone, Debug, Serialize)]
pub struct TreeJoint {
    pub name: String,
    pub kind: String,
    pub parent: String,
    pub child: String,
    pub xyz: Vec3,
    pub rpy: Vec3,
    pub axis: Vec3,
    pub dof: Option<usize>,
    /// The joint this one follows (`<mimic>`, unless mimic joints are independent DOF).
    pub mimic: Option<TreeMimic>,
}

/// A mimic joint's drive: its position is `multiplier` times the position of `joint`, plus `offset`.
#[derive(Clone, Debug, Serialize)]
pub struct TreeMimic {
    pub joint: String,
    pub multiplier: f64,
    pub offset: f64,
}

/// A visual primitive of a link, for drawing.
#[derive(Clone, Debug, Serialize)]
pub struct Visual {
    pub kind: String,
    pub size: Vec<f64>,
    pub xyz: Vec3,
    pub rpy: Vec3,
}

#[derive(Clone, Debug, Serialize)]
pub struct TreeLink {
    pub name: String,
    pub visuals: Vec<Visual>,
    /// The mass of its `<inertial>` and the centre of mass in the link's frame (what a pose's potential energy
    /// needs).
    pub mass: f64,
    pub com: Vec3,
}

/// The free 6-DOF joint of a floating base (Pinocchio's free-flyer): the base link's pose in the world is the
/// configuration's first seven numbers (position, unit quaternion x y z w), its twist in the base frame (linear
/// then angular) the first six velocities, the wrench on it (force then moment, base frame) P's first six entries.
#[derive(Clone, Debug, Serialize)]
pub struct FloatingBase {
    /// The link that carries the base frame.
    pub link: String,
    /// The URDF's own `floating` joint (None: the free joint was added at the root link).
    pub joint: Option<String>,
    /// Inertial parameters of the base link and the links welded to it, about the base frame.
    pub inertia: Inertia10,
    /// The free joint's placement in the world (the floating joint's origin; identity when added).
    pub rot: Mat3,
}

/// The velocity coordinates of a floating base, first in the DOF order (Pinocchio's free-flyer order).
pub const BASE_VELOCITY_NAMES: [&str; 6] = [
    "base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz",
];

/// The configuration coordinates of a floating base, first in q: position, then the quaternion x y z w.
pub const BASE_CONFIG_NAMES: [&str; 7] = [
    "base_x", "base_y", "base_z", "base_qx", "base_qy", "base_qz", "base_qw",
];

/// The DOF a floating base adds (its velocity coordinates).
pub const BASE_DOFS: usize = 6;

/// The robot: DOF order is the depth-first order of the kinematic tree (children in URDF declaration order),
/// the order Pinocchio uses; `Robot::dof_index` reads any result by joint name.
#[derive(Clone, Debug, Serialize)]
pub struct Robot {
    pub name: String,
    pub dofs: Vec<Dof>,
    /// Bodies in depth-first order (a parent always before its children).
    pub bodies: Vec<Body>,
    /// Gravity acceleration in the root frame.
    pub gravity: Vec3,
    /// The root frame's orientation in the URDF's root link frame (identity unless `frames::internal` turned
    /// it; closure rows and world anchors are in the URDF's frame).
    pub base_rot: Mat3,
    pub links: Vec<TreeLink>,
    pub joints: Vec<TreeJoint>,
    /// Loop-closing joints (the mechanism is the tree plus these).
    pub loops: Vec<Loop>,
    /// Joints a `<transmission>` drives (the ROS convention for the active joints of a closed chain).
    pub transmissions: Vec<String>,
    /// rpy angles that are close to, but not within `RIGHT_ANGLE_TOL` of, a multiple of pi/2 (not snapped).
    pub near_right_angles: Vec<NearRightAngle>,
    /// Moving links whose inertia breaks the triangle inequality (kept; reported).
    pub inertia_warnings: Vec<String>,
    /// What of the URDF has no effect and is ignored (a `<mimic>` on a fixed joint; reported).
    pub ignored: Vec<String>,
    /// The joint-space terms its DOF forces add (none by default).
    pub joint_terms: JointTerms,
    /// What the algebra of its internal frames took as exact (`frames_snapped`, `frames_rounded`; zero in the
    /// URDF's frames): counted into a model's tally for the framing it is built in.
    pub frame_approximations: crate::rules::numeric::Approximations,
    /// The free joint at the root when the robot floats (its velocity coordinates are DOFs 0 to 5).
    pub floating: Option<FloatingBase>,
    /// The URDF's root link (a fixed base is bolted there).
    pub root_link: String,
}

/// An rpy angle probably meant as a right angle: where, its value, the multiple of pi/2 and the distance.
#[derive(Clone, Debug, Serialize)]
pub struct NearRightAngle {
    pub element: String,
    pub value: f64,
    pub nearest: f64,
    pub distance: f64,
}

impl Robot {
    /// The joint-space parameters its `joint_terms` ask for, DOF by DOF (Ia1, Fv1, Fc1, Fo1, Ia2, ...).
    pub fn joint_params(&self) -> Vec<JointParam> {
        let kinds = self.joint_terms.kinds();
        let mut out = Vec::new();
        for (j, d) in self.dofs.iter().enumerate() {
            for &k in &kinds {
                let value = match k {
                    1 => d.damping,
                    2 => d.friction,
                    _ => 0.0,
                };
                out.push(JointParam {
                    dof: j,
                    kind: k,
                    name: format!("{}{}", JointTerms::NAMES[k], j + 1),
                    value,
                });
            }
        }
        out
    }

    pub fn dof_names(&self) -> Vec<String> {
        self.dofs.iter().map(|d| d.joint.clone()).collect()
    }

    /// The names of the configuration q in order: a floating base's seven coordinates first, then the DOFs'
    /// joints (one per DOF otherwise).
    pub fn config_names(&self) -> Vec<String> {
        let joints = self
            .dofs
            .iter()
            .skip(self.base_dofs())
            .map(|d| d.joint.clone());
        match self.floating {
            Some(_) => BASE_CONFIG_NAMES
                .iter()
                .map(|s| s.to_string())
                .chain(joints)
                .collect(),
            None => joints.collect(),
        }
    }

    /// Entries of the configuration q (the DOFs, plus one for a floating base's quaternion).
    pub fn config_len(&self) -> usize {
        self.dofs.len() + usize::from(self.floating.is_some())
    }

    /// Where joint DOF `dof` (not a base coordinate) sits in the configuration q.
    pub fn config_index(&self, dof: usize) -> usize {
        dof + usize::from(self.floating.is_some())
    }

    /// The DOFs the base contributes (6 for a floating base, else 0).
    pub fn base_dofs(&self) -> usize {
        if self.floating.is_some() {
            BASE_DOFS
        } else {
            0
        }
    }

    /// Which base model is used, in words.
    pub fn base_model(&self) -> &'static str {
        if self.floating.is_some() {
            "floating base (free-flyer root)"
        } else {
            "fixed base"
        }
    }

    /// A fixed-base robot whose root link is not a link named `world` may be meant to move freely (a legged
    /// robot, a humanoid): the note that says how it is modelled and how to float it.
    pub fn floating_base_note(&self) -> Option<String> {
        (self.floating.is_none() && self.root_link != "world").then(|| {
            format!(
                "note: modelled with a fixed base (root link \"{}\" bolted to the world); for a robot that moves freely \
                 (legged, humanoid) use --floating-base (JS floatingBase: true)",
                self.root_link
            )
        })
    }

    pub fn dof_index(&self, joint: &str) -> Option<usize> {
        self.dofs.iter().position(|d| d.joint == joint)
    }

    /// Number of bodies each DOF moves (its bodies and their descendants).
    pub fn moved_bodies(&self) -> Vec<usize> {
        let mut below = vec![1usize; self.bodies.len()];
        for k in (0..self.bodies.len()).rev() {
            if let Some(p) = self.bodies[k].parent {
                below[p] += below[k];
            }
        }
        let mut out = vec![0; self.dofs.len()];
        for (k, b) in self.bodies.iter().enumerate() {
            out[b.drive.dof] = out[b.drive.dof].max(below[k]);
        }
        out
    }
}
