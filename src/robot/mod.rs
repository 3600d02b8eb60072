//! The robot as symdyn sees it: moving bodies in a tree, each attached by one revolute or prismatic joint,
//! fixed joints already merged, inertial parameters about the body frame, gravity.

pub mod bundled;
pub mod frames;
pub mod inertia;
pub mod loops;
pub mod mat3;
pub mod urdf;
mod urdf_text;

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
#[derive(Clone, Debug, Serialize)]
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
}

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
    /// What the algebra of its internal frames took as exact (`frames_snapped`, `frames_rounded`; zero in the
    /// URDF's frames): counted into a model's tally for the framing it is built in.
    pub frame_approximations: crate::rules::numeric::Approximations,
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
    pub fn dof_names(&self) -> Vec<String> {
        self.dofs.iter().map(|d| d.joint.clone()).collect()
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
