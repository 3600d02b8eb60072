//! A floating base's centroidal momentum matrix A_G(q) from its inertia matrix: H's first six rows map the
//! velocities to the robot's momentum about the base origin in base axes (linear L, angular K); moved to the
//! centre of mass c = MS / M (K - c x L) and turned into world axes, they are A_G (Wensing and Orin).

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::robot::Robot;
use crate::rules::error::{Error, Result};

/// A_G as graph nodes (6 x DOF, row-major) in a copy of H's graph; `h` is H row-major over the DOFs, a floating
/// base's six first. Needs the total mass as a number (a symbolic model would divide by its parameters).
pub fn build(
    robot: &Robot,
    graph: &Graph,
    h: &[NodeId],
    symbols: &mut Symbols,
) -> Result<(Graph, Vec<NodeId>)> {
    let Some(base) = &robot.floating else {
        return Err(Error::Argument(format!(
            "output Ag (the centroidal momentum matrix) is for a floating base; robot \"{}\" has a fixed base \
             (pass --floating-base, JS floatingBase: true)",
            robot.name
        )));
    };
    let n = robot.dofs.len();
    let mut g = graph.clone();
    let mass = g.as_const(h[0]).filter(|m| *m > 0.0).ok_or_else(|| {
        Error::Argument(
            "output Ag needs the total mass as a number: it is not written for a symbolic model (its centre of \
             mass divides by the masses)"
                .into(),
        )
    })?;
    // MS = M c in base axes, where H's upper-right block -[MS]x has it
    let ms = [h[n + 5], h[2 * n + 3], h[4]];
    let inv_m = g.constant(1.0 / mass);
    let c: [NodeId; 3] = ms.map(|x| g.mul(inv_m, x));
    // the orientation of the base in the world: R_0 R
    let r: [[NodeId; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let terms: Vec<NodeId> = (0..3)
                .map(|k| {
                    let v = symbols.intern(Var::BaseRot((3 * k + j) as u8));
                    let v = g.var(v, symbols);
                    let k0 = g.constant(base.rot[i][k]);
                    g.mul(k0, v)
                })
                .collect();
            g.sum(&terms)
        })
    });
    let mut ag = vec![g.constant(0.0); 6 * n];
    for col in 0..n {
        let l: [NodeId; 3] = std::array::from_fn(|a| h[a * n + col]);
        let k: [NodeId; 3] = std::array::from_fn(|a| h[(3 + a) * n + col]);
        // K - c x L
        let kg: [NodeId; 3] = std::array::from_fn(|a| {
            let (y, z) = ((a + 1) % 3, (a + 2) % 3);
            let p = g.mul(c[y], l[z]);
            let q = g.mul(c[z], l[y]);
            let cross = g.sub(p, q);
            g.sub(k[a], cross)
        });
        for a in 0..3 {
            let lw: Vec<NodeId> = (0..3).map(|b| g.mul(r[a][b], l[b])).collect();
            let kw: Vec<NodeId> = (0..3).map(|b| g.mul(r[a][b], kg[b])).collect();
            ag[a * n + col] = g.sum(&lw);
            ag[(3 + a) * n + col] = g.sum(&kw);
        }
    }
    Ok((g, ag))
}
