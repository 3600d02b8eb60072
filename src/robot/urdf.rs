//! URDF text -> `Robot`. The only module that knows urdf-rs: every check on user input happens here.

use super::{
    Anchor, Body, Dof, Drive, Inertia10, JointKind, Loop, Mat3, Robot, TreeJoint, TreeLink, Vec3,
    Visual,
};
use crate::robot::mat3::{mat_mul, mat_vec, rpy_matrix, transpose, IDENTITY};
use crate::rules::error::{shorten, Error, Result};
use crate::rules::limits::{MAX_QUOTED_CHARS, MAX_XML_DEPTH, MAX_XML_ELEMENTS};
use std::collections::HashMap;

/// Largest URDF accepted (bytes): real robots are well under 1 MB; this keeps a hostile input from exhausting memory.
pub const MAX_URDF_BYTES: usize = 16 << 20;

/// Most moving joints accepted (DOF indices are 16-bit in the expression algebra).
pub const MAX_BODIES: usize = 4096;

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

/// `text` with every XML comment blanked (same byte offsets and lines), so searches skip comments.
fn blank_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(a) = rest.find("<!--") {
        out.push_str(&rest[..a]);
        let end = rest[a..].find("-->").map_or(rest.len(), |b| a + b + 3);
        for c in rest[a..end].chars() {
            // one blank per byte, so offsets stay those of `text`
            let blank = if c == '\n' { "\n" } else { " " };
            out.push_str(&blank.repeat(c.len_utf8()));
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

fn line_of(text: &str, pos: usize) -> usize {
    text[..pos].matches('\n').count() + 1
}

/// The `<joint name="..">` or `<link name="..">` element enclosing byte `pos`, as `joint "name"`.
fn enclosing(text: &str, pos: usize) -> Option<Element> {
    let before = &text[..pos];
    let (kind, open) = ["joint", "link"]
        .into_iter()
        .filter_map(|k| before.rfind(&format!("<{k} ")).map(|i| (k, i)))
        .max_by_key(|x| x.1)?;
    if before[open..].contains(&format!("</{kind}>")) {
        return None;
    }
    let tag = &before[open..];
    let a = tag.find("name=\"")? + 6;
    let b = tag[a..].find('"')?;
    Some((kind, tag[a..a + b].to_string()))
}

/// Attributes that hold one number.
const NUMBER_ATTRS: &[&str] = &[
    "value",
    "ixx",
    "ixy",
    "ixz",
    "iyy",
    "iyz",
    "izz",
    "radius",
    "length",
    "multiplier",
    "offset",
    "lower",
    "upper",
    "effort",
    "velocity",
    "damping",
    "friction",
];

/// The first single-number attribute (outside comments) that does not read as a number, with its place.
fn bad_number_attribute(text: &str) -> Option<String> {
    let clean = blank_comments(text);
    let mut i = 0;
    while let Some(eq) = clean[i..].find("=\"").map(|e| e + i) {
        let start = clean[..eq]
            .rfind(|c: char| c.is_whitespace() || c == '<')
            .map_or(0, |k| k + 1);
        let name = &clean[start..eq];
        let vstart = eq + 2;
        let vend = clean[vstart..].find('"').map(|e| e + vstart)?;
        let value = &clean[vstart..vend];
        if NUMBER_ATTRS.contains(&name) && value.trim().parse::<f64>().is_err() {
            let tag_start = clean[..eq].rfind('<').map_or(0, |k| k + 1);
            let tag = clean[tag_start..].split_whitespace().next().unwrap_or("");
            let tag = shorten(tag, MAX_QUOTED_CHARS);
            let place = match enclosing(&clean, eq) {
                Some((k, n)) => format!("{k} \"{n}\" <{tag}>"),
                None => format!("<{tag}>"),
            };
            return Some(format!(
                "line {}: {place}: attribute {name}: \"{value}\" is not a number",
                line_of(&clean, eq)
            ));
        }
        i = vend + 1;
    }
    None
}

/// An element of the URDF: ("joint" or "link", its name).
type Element = (&'static str, String);

/// The first place outside comments where `needle` occurs: (line, enclosing element, byte offset).
fn locate(text: &str, needle: &str) -> Option<(usize, Option<Element>, usize)> {
    let clean = blank_comments(text);
    let pos = clean.find(needle)?;
    Some((line_of(&clean, pos), enclosing(&clean, pos), pos))
}

/// Where tags stop nesting: `line N: </x> closes <y ...> opened at line M` (the XML parser gives no position).
/// Lines are counted as the scan goes, so a large input costs one pass.
fn nesting_error(text: &str) -> Option<String> {
    let clean = blank_comments(text);
    let mut stack: Vec<(String, usize, usize)> = Vec::new(); // (name, line, offset)
    let (mut i, mut line, mut counted) = (0, 1, 0);
    while let Some(a) = clean[i..].find('<').map(|a| a + i) {
        line += clean[counted..a].matches('\n').count();
        counted = a;
        let end = clean[a..].find('>').map(|b| a + b)?;
        let tag = &clean[a + 1..end];
        i = end + 1;
        if tag.starts_with('?') || tag.starts_with('!') || tag.ends_with('/') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            let name = shorten(name.trim(), MAX_QUOTED_CHARS);
            match stack.pop() {
                Some((open, _, _)) if open == name => {}
                Some((open, opened_line, off)) => {
                    let opened = clean[off..].split('>').next().unwrap_or("");
                    return Some(format!(
                        "line {line}: </{name}> closes {}> (<{open}> opened at line {opened_line} is never closed)",
                        shorten(opened.trim_end(), 2 * MAX_QUOTED_CHARS)
                    ));
                }
                None => return Some(format!("line {line}: </{name}> closes no open element")),
            }
        } else {
            let name = tag.split_whitespace().next().unwrap_or("");
            stack.push((shorten(name, MAX_QUOTED_CHARS).into_owned(), line, a));
        }
    }
    stack
        .last()
        .map(|(n, line, _)| format!("<{n}> opened at line {line} is never closed"))
}

/// Refuses XML nested deeper than `MAX_XML_DEPTH` or holding more than `MAX_XML_ELEMENTS` elements, before any
/// parser sees it: the parsers recurse once per level and build a node per element. One pass without
/// recursion over the tags (comments, CDATA and processing instructions skipped); what it cannot read it
/// leaves to the parser to refuse.
fn check_xml_shape(text: &str) -> Result<()> {
    let b = text.as_bytes();
    // the index just past `pat` searched from `from`, or the end
    let past = |from: usize, pat: &str| {
        text[from..]
            .find(pat)
            .map_or(b.len(), |k| from + k + pat.len())
    };
    // the index just past the `>` that ends a tag begun before `from` (skipping quoted values), and whether
    // the tag ends in `/>`; a `<` (never in a well-formed tag, not even quoted) ends it, so that every tag
    // after a malformed one is still counted
    let tag_end = |from: usize| -> (usize, bool) {
        let mut quote = 0u8;
        for (k, &c) in b[from..].iter().enumerate() {
            match c {
                b'<' => return (from + k, false),
                _ if quote != 0 && c == quote => quote = 0,
                _ if quote != 0 => {}
                b'"' | b'\'' => quote = c,
                b'>' => return (from + k + 1, k > 0 && b[from + k - 1] == b'/'),
                _ => {}
            }
        }
        (b.len(), false)
    };
    let refuse = |at: usize, limit, what, max| {
        Err(Error::XmlLimit {
            limit,
            what,
            max,
            line: line_of(text, at),
        })
    };
    let (mut i, mut depth, mut elements) = (0, 0usize, 0usize);
    while let Some(a) = text[i..].find('<').map(|k| k + i) {
        let rest = &text[a..];
        i = if rest.starts_with("<!--") {
            past(a + 4, "-->")
        } else if rest.starts_with("<![CDATA[") {
            past(a + 9, "]]>")
        } else if rest.starts_with("<?") {
            past(a + 2, "?>")
        } else if rest.starts_with("<!") {
            tag_end(a + 2).0
        } else if rest.starts_with("</") {
            depth = depth.saturating_sub(1);
            tag_end(a + 2).0
        } else {
            let (end, empty) = tag_end(a + 1);
            elements += 1;
            if elements > MAX_XML_ELEMENTS {
                return refuse(a, "element-count", "elements", MAX_XML_ELEMENTS);
            }
            if !empty {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    return refuse(a, "nesting", "levels of nested elements", MAX_XML_DEPTH);
                }
            }
            end
        };
    }
    Ok(())
}

/// urdf-rs's messages do not say where; say which line, element and attribute failed where we can.
fn xml_error(e: urdf_rs::UrdfError, text: &str) -> Error {
    let msg = e.to_string();
    if msg.contains("Wrong vector element count") {
        if let (Some(a), Some(b)) = (msg.find('['), msg.rfind(']')) {
            let bad = &msg[a + 1..b];
            if let Some((line, el, pos)) = locate(text, &format!("=\"{bad}\"")) {
                let clean = blank_comments(text);
                let head = &clean[..pos];
                let attr_start = head.rfind(|c: char| c.is_whitespace()).map_or(0, |i| i + 1);
                let attr = &head[attr_start..];
                let tag_start = head.rfind('<').map_or(0, |i| i + 1);
                let tag = head[tag_start..].split_whitespace().next().unwrap_or("");
                let (tag, attr) = (
                    shorten(tag, MAX_QUOTED_CHARS),
                    shorten(attr, MAX_QUOTED_CHARS),
                );
                let place = match el {
                    Some((k, n)) => format!("{k} \"{n}\" <{tag}>"),
                    None => format!("<{tag}>"),
                };
                return Error::Xml(format!(
                    "line {line}: {place}: attribute {attr}: cannot read three numbers from \"{bad}\""
                ));
            }
        }
    }
    if let Some(a) = msg.find("unknown variant `") {
        let v = &msg[a + 17..];
        let v = &v[..v.find('`').unwrap_or(v.len())];
        if let Some((line, Some(("joint", joint)), _)) = locate(text, &format!("type=\"{v}\"")) {
            return Error::Unsupported {
                joint,
                kind: format!("\"{v}\" (unknown joint type, line {line})"),
            };
        }
    }
    if msg.contains("invalid float literal") || msg.contains("invalid digit") {
        if let Some(m) = bad_number_attribute(text) {
            return Error::Xml(m);
        }
    }
    if msg.contains("not properly nested") {
        if let Some(m) = nesting_error(text) {
            return Error::Xml(format!("{msg}: {m}"));
        }
    }
    // the parser's message may echo a whole value, unquoted
    Error::Xml(shorten(&msg, 4 * MAX_QUOTED_CHARS).into_owned())
}

struct LinkPlace {
    body: Option<usize>,
    rot: Mat3,
    pos: Vec3,
}

/// Read a URDF into a `Robot` (gravity set to `gravity`). `mimic`: honour `<mimic>` (else mimic joints are DOFs).
pub fn robot_from_urdf(text: &str, gravity: Vec3, mimic: bool) -> Result<Robot> {
    robot_from_urdf_snapped(text, gravity, mimic, crate::rules::numeric::RIGHT_ANGLE_TOL)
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
pub fn robot_from_urdf_snapped(text: &str, gravity: Vec3, mimic: bool, snap: f64) -> Result<Robot> {
    let mut near: Vec<super::NearRightAngle> = Vec::new();
    let mut inertia_warnings: Vec<String> = Vec::new();
    if text.len() > MAX_URDF_BYTES {
        return Err(Error::TooLarge {
            size: text.len(),
            limit: MAX_URDF_BYTES,
        });
    }
    // before any parser (urdf-rs here, xml-rs in `loops::read` below) recurses into the text
    check_xml_shape(text)?;
    let u = urdf_rs::read_from_string(text).map_err(|e| xml_error(e, text))?;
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
            .get(j.parent.link.as_str())
            .ok_or_else(|| Error::MissingLink {
                joint: j.name.clone(),
                role: "parent",
                link: j.parent.link.clone(),
            })?;
        let c = *link_index
            .get(j.child.link.as_str())
            .ok_or_else(|| Error::MissingLink {
                joint: j.name.clone(),
                role: "child",
                link: j.child.link.clone(),
            })?;
        if let Some(other) = parent_joint[c] {
            return Err(Error::Topology(format!(
                "link \"{}\" is the child of two joints, \"{}\" and \"{}\" (closed chains are not read from URDF)",
                j.child.link, u.joints[other].name, j.name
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

    // Depth-first traversal from the root, children in declaration order.
    let mut place: Vec<Option<LinkPlace>> = (0..u.links.len()).map(|_| None).collect();
    place[roots[0]] = Some(LinkPlace {
        body: None,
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
            stack.push(link_index[u.joints[ji].child.link.as_str()]);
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
            let l = link_index[j.parent.link.as_str()];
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
            let kind = match j.joint_type {
                urdf_rs::JointType::Fixed => None,
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    Some(JointKind::Revolute)
                }
                urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
                ref other => {
                    return Err(Error::Unsupported {
                        joint: j.name.clone(),
                        kind: format!("{other:?}").to_lowercase(),
                    })
                }
            };
            let axis_raw = check3(format!("joint \"{}\" <axis>", j.name), "xyz", &j.axis.xyz)?;
            let mut dof_of_joint = None;
            match kind {
                None => {
                    if j.mimic.is_some() && mimic {
                        return Err(Error::Mimic {
                            joint: j.name.clone(),
                            reason: "on a fixed joint".into(),
                        });
                    }
                    place[c] = Some(LinkPlace {
                        body: parent_body,
                        rot,
                        pos,
                    });
                }
                Some(kind) => {
                    let n = axis_raw.iter().map(|x| x * x).sum::<f64>().sqrt();
                    if n < 1e-12 {
                        return Err(Error::BadNumber {
                            element: format!("joint \"{}\" <axis>", j.name),
                            attribute: "xyz",
                            value: "0 0 0 (the axis must not be zero)".into(),
                        });
                    }
                    let axis = if (n - 1.0).abs() < 1e-15 {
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
                        }
                        None => {
                            drive.dof = dofs.len();
                            dof_of_joint = Some(dofs.len());
                            dofs.push(Dof {
                                joint: j.name.clone(),
                                kind,
                                continuous: j.joint_type == urdf_rs::JointType::Continuous,
                            });
                        }
                    }
                    bodies.push(Body {
                        link: j.child.link.clone(),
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
                        rot: IDENTITY,
                        pos: [0.0; 3],
                    });
                }
            }
            tree_joints.push(TreeJoint {
                name: j.name.clone(),
                kind: format!("{:?}", j.joint_type).to_lowercase(),
                parent: j.parent.link.clone(),
                child: j.child.link.clone(),
                xyz,
                rpy,
                axis: axis_raw,
                dof: dof_of_joint,
            });
        }
    }
    resolve_mimics(&mut bodies, &mimic_of, &u)?;

    // Inertia of every link, merged into its body.
    let mut links = Vec::with_capacity(u.links.len());
    for (li, link) in u.links.iter().enumerate() {
        let el = format!("link \"{}\" <inertial>", link.name);
        let ine = &link.inertial;
        let m = check1(&el, "mass", ine.mass.value)?;
        if m < 0.0 {
            return Err(Error::BadNumber {
                element: el,
                attribute: "mass",
                value: m.to_string(),
            });
        }
        let i = &ine.inertia;
        for (name, x) in [
            ("ixx", i.ixx),
            ("ixy", i.ixy),
            ("ixz", i.ixz),
            ("iyy", i.iyy),
            ("iyz", i.iyz),
            ("izz", i.izz),
        ] {
            check1(
                &format!("link \"{}\" <inertia>", link.name),
                attr_name(name),
                x,
            )?;
        }
        let xyz = check3(format!("{el} <origin>"), "xyz", &ine.origin.xyz)?;
        let rpy = check3(format!("{el} <origin>"), "rpy", &ine.origin.rpy)?;
        let rpy = snap_rpy(rpy, snap, &format!("{el} <origin>"), &mut near);
        let lp = place[li]
            .as_ref()
            .expect("every link is placed: one root and no cycle");
        if let Some(b) = lp.body {
            // links welded to the world do not move: only moving ones must be rigid bodies
            if let Some(w) = super::inertia::check_physical(
                &link.name,
                &[
                    [i.ixx, i.ixy, i.ixz],
                    [i.ixy, i.iyy, i.iyz],
                    [i.ixz, i.iyz, i.izz],
                ],
            )? {
                inertia_warnings.push(w);
            }
            let r = mat_mul(&lp.rot, &rpy_matrix(rpy));
            let c = {
                let v = mat_vec(&lp.rot, &xyz);
                [lp.pos[0] + v[0], lp.pos[1] + v[1], lp.pos[2] + v[2]]
            };
            let ic_local = [
                [i.ixx, i.ixy, i.ixz],
                [i.ixy, i.iyy, i.iyz],
                [i.ixz, i.iyz, i.izz],
            ];
            let ic = mat_mul(&mat_mul(&r, &ic_local), &transpose(&r));
            bodies[b].inertia = bodies[b].inertia.plus(&Inertia10::from_com(m, c, ic));
        }
        links.push(TreeLink {
            name: link.name.clone(),
            visuals: link.visual.iter().map(visual).collect(),
        });
    }
    if dofs.is_empty() {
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
    let elements = super::loops::read(text)?;
    let loops = resolve_loops(&elements.loops, &link_index, &place)?;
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
        frame_approximations: Default::default(),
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
                if n < 1e-12 {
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

fn attr_name(n: &str) -> &'static str {
    match n {
        "ixx" => "ixx",
        "ixy" => "ixy",
        "ixz" => "ixz",
        "iyy" => "iyy",
        "iyz" => "iyz",
        _ => "izz",
    }
}

/// A mimic joint follows its mimicked joint (transitively): value = multiplier * q_dof + offset.
fn resolve_mimics(
    bodies: &mut [Body],
    mimic_of: &[(usize, String, f64, f64)],
    u: &urdf_rs::Robot,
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

fn visual(v: &urdf_rs::Visual) -> Visual {
    let (kind, size) = match &v.geometry {
        urdf_rs::Geometry::Box { size } => ("box", size.to_vec()),
        urdf_rs::Geometry::Cylinder { radius, length } => ("cylinder", vec![*radius, *length]),
        urdf_rs::Geometry::Capsule { radius, length } => ("cylinder", vec![*radius, *length]),
        urdf_rs::Geometry::Sphere { radius } => ("sphere", vec![*radius]),
        urdf_rs::Geometry::Mesh { scale, .. } => (
            "mesh",
            scale.as_ref().map_or(vec![1.0, 1.0, 1.0], |s| s.to_vec()),
        ),
    };
    let finite = |a: [f64; 3]| a.map(|x| if x.is_finite() { x } else { 0.0 });
    Visual {
        kind: kind.into(),
        size: size
            .into_iter()
            .map(|x| if x.is_finite() { x } else { 0.0 })
            .collect(),
        xyz: finite(*v.origin.xyz),
        rpy: finite(*v.origin.rpy),
    }
}
