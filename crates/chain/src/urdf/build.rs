//! From the URDF tree to the serial chain base → tool: fixed and locked joints merged into
//! the parent body (as Pinocchio's `buildReducedModel` does), off-path moving joints refused.

use std::collections::HashMap;
use std::string::{String, ToString};
use std::vec::Vec;

use super::parse::{RawJoint, RawRobot};
use super::ChainSpec;
use crate::error::{ChainError, Result};
use crate::inertia::SpatialInertia;
use crate::model::{JointDrive, JointKind, Link};
use crate::spatial::{axis_angle, dot, identity, scale, Placement};

/// A chain in f64 with a runtime length, before the check against N.
#[derive(Debug)]
pub(crate) struct Built {
    pub(crate) links: Vec<Link<f64>>,
    pub(crate) names: Vec<String>,
    pub(crate) tool: Placement<f64>,
}

/// What a URDF joint becomes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Role {
    /// The k-th moving joint of the chain.
    Moving(usize),
    /// Rigid: fixed, or locked at the given position.
    Rigid(f64),
}

fn name_error(file: &str, what: &'static str, name: &str, expected: &str) -> ChainError {
    ChainError::Name {
        file: file.to_string(),
        what,
        name: name.to_string(),
        expected: expected.to_string(),
    }
}

fn kind_of(joint: &RawJoint) -> Option<JointKind> {
    match joint.kind.as_str() {
        "revolute" | "continuous" => Some(JointKind::Revolute),
        "prismatic" => Some(JointKind::Prismatic),
        _ => None,
    }
}

fn unit_axis(file: &str, joint: &RawJoint) -> Result<[f64; 3]> {
    let n = dot(joint.axis, joint.axis).sqrt();
    if n > 1e-9 {
        Ok(scale(1.0 / n, joint.axis))
    } else {
        Err(ChainError::Malformed {
            file: file.to_string(),
            line: joint.line,
            element: "axis",
            key: "xyz",
            value: std::format!("{:?}", joint.axis),
            expected: "a non-zero axis",
        })
    }
}

/// The joints from the root link to `tool`, root first, and the root's name.
fn path_to_tool(file: &str, robot: &RawRobot, tool: &str) -> Result<(Vec<usize>, String)> {
    let mut parent_joint: HashMap<&str, usize> = HashMap::new();
    for (j, joint) in robot.joints.iter().enumerate() {
        if parent_joint.insert(joint.child.as_str(), j).is_some() {
            return Err(name_error(
                file,
                "link",
                &joint.child,
                "exactly one parent joint (a tree)",
            ));
        }
    }
    let known: HashMap<&str, ()> = robot.links.iter().map(|l| (l.name.as_str(), ())).collect();
    for joint in &robot.joints {
        for link in [&joint.parent, &joint.child] {
            if !known.contains_key(link.as_str()) {
                return Err(name_error(file, "link", link, "a <link> of the URDF"));
            }
        }
    }
    if let Some(second) = robot
        .links
        .iter()
        .filter(|l| !parent_joint.contains_key(l.name.as_str()))
        .nth(1)
    {
        return Err(name_error(
            file,
            "link",
            &second.name,
            "a single root link (one tree)",
        ));
    }
    if !known.contains_key(tool) {
        return Err(name_error(file, "tool link", tool, "a <link> of the URDF"));
    }
    let mut path = Vec::new();
    let mut link = tool;
    while let Some(&j) = parent_joint.get(link) {
        if path.len() > robot.joints.len() {
            return Err(name_error(file, "link", link, "a tree without cycles"));
        }
        path.push(j);
        link = robot.joints[j].parent.as_str();
    }
    path.reverse();
    Ok((path, link.to_string()))
}

/// Each joint's role, checked: unsupported types, mimics, off-path moving joints.
fn roles(
    file: &str,
    robot: &RawRobot,
    spec: &ChainSpec,
    path: &[usize],
    base: &str,
    tool: &str,
) -> Result<Vec<Role>> {
    for (name, _) in &spec.locked {
        match robot.joints.iter().find(|j| &j.name == name) {
            Some(j) if kind_of(j).is_some() => {}
            _ => {
                return Err(name_error(
                    file,
                    "locked joint",
                    name,
                    "a revolute, continuous or prismatic joint",
                ))
            }
        }
    }
    let mut roles = Vec::with_capacity(robot.joints.len());
    for (j, joint) in robot.joints.iter().enumerate() {
        let locked = spec
            .locked
            .iter()
            .find(|(n, _)| n == &joint.name)
            .map(|(_, q)| *q);
        let role = match (joint.kind.as_str(), locked) {
            ("fixed", _) => Role::Rigid(0.0),
            (_, Some(q)) => Role::Rigid(q),
            (kind, None) if kind_of(joint).is_none() => {
                return Err(ChainError::UnsupportedJoint {
                    file: file.to_string(),
                    line: joint.line,
                    joint: joint.name.clone(),
                    kind: kind.to_string(),
                })
            }
            _ if !path.contains(&j) => {
                return Err(ChainError::NotSerial {
                    file: file.to_string(),
                    line: joint.line,
                    joint: joint.name.clone(),
                    base: base.to_string(),
                    tool: tool.to_string(),
                })
            }
            _ => {
                if let Some(of) = &joint.mimic {
                    return Err(ChainError::Mimic {
                        file: file.to_string(),
                        line: joint.line,
                        joint: joint.name.clone(),
                        of: of.clone(),
                    });
                }
                Role::Moving(0)
            }
        };
        roles.push(role);
    }
    // Number the moving joints base → tool (Pinocchio's depth-first order on a chain).
    let mut moving = 0;
    for &j in path {
        if let Role::Moving(k) = &mut roles[j] {
            *k = moving;
            moving += 1;
        }
    }
    Ok(roles)
}

/// The rigid motion of a joint at position q.
fn joint_motion(kind: JointKind, axis: [f64; 3], q: f64) -> Placement<f64> {
    match kind {
        JointKind::Revolute => Placement {
            rotation: axis_angle(axis, q),
            translation: [0.0; 3],
        },
        JointKind::Prismatic => Placement {
            rotation: identity(),
            translation: scale(q, axis),
        },
    }
}

/// Each link's body (None = the base) and its placement in that body's frame.
type Frames<'a> = HashMap<&'a str, (Option<usize>, Placement<f64>)>;

/// Places every link reachable from the base in its body's frame, and makes the moving
/// joints' links (with zero inertia) and names, base to tool.
fn place<'a>(
    file: &str,
    robot: &'a RawRobot,
    roles: &[Role],
    base: &'a str,
) -> Result<(Frames<'a>, Vec<Link<f64>>, Vec<String>)> {
    let mut frame: Frames<'a> = HashMap::new();
    frame.insert(base, (None, Placement::identity()));
    let count = roles
        .iter()
        .filter(|r| matches!(r, Role::Moving(_)))
        .count();
    let mut slots: Vec<Option<Link<f64>>> = std::vec![None; count];
    let mut names = std::vec![String::new(); count];
    // Joints in tree order: repeat until every joint whose parent is placed is placed.
    let mut done = std::vec![false; robot.joints.len()];
    let mut progress = true;
    while progress {
        progress = false;
        for (j, joint) in robot.joints.iter().enumerate() {
            let Some(&(body, parent_in_body)) = frame.get(joint.parent.as_str()) else {
                continue;
            };
            if done[j] {
                continue;
            }
            let origin = parent_in_body.compose(&joint.origin);
            let placed = match (roles[j], kind_of(joint)) {
                (Role::Rigid(q), Some(k)) => (
                    body,
                    origin.compose(&joint_motion(k, unit_axis(file, joint)?, q)),
                ),
                (Role::Rigid(_), None) => (body, origin),
                (Role::Moving(k), kind) => {
                    slots[k] = Some(Link {
                        joint_placement: origin,
                        kind: kind.unwrap_or(JointKind::Revolute),
                        axis: unit_axis(file, joint)?,
                        limits: joint.limits,
                        drive: JointDrive::default(),
                        inertia: SpatialInertia::zero(),
                    });
                    names[k] = joint.name.clone();
                    (Some(k), Placement::identity())
                }
            };
            frame.insert(joint.child.as_str(), placed);
            done[j] = true;
            progress = true;
        }
    }
    Ok((frame, slots.into_iter().flatten().collect(), names))
}

/// Builds the chain to `spec.tool` from a parsed URDF.
pub(crate) fn build(file: &str, robot: &RawRobot, spec: &ChainSpec) -> Result<Built> {
    let (path, base) = path_to_tool(file, robot, &spec.tool)?;
    let roles = roles(file, robot, spec, &path, &base, &spec.tool)?;
    let (frame, mut links, names) = place(file, robot, &roles, &base)?;
    let mut has_inertial = std::vec![false; links.len()];
    for link in &robot.links {
        let (Some(&(Some(body), placement)), Some(inertial)) =
            (frame.get(link.name.as_str()), &link.inertial)
        else {
            continue;
        };
        links[body].inertia = links[body].inertia.add(&inertial.transformed(&placement));
        has_inertial[body] = true;
    }
    if let Some(k) = has_inertial.iter().position(|has| !has) {
        let link = robot
            .joints
            .iter()
            .find(|j| j.name == names[k])
            .map_or("", |j| &j.child);
        return Err(ChainError::MissingInertial {
            file: file.to_string(),
            joint: names[k].clone(),
            link: link.to_string(),
        });
    }
    for (name, drive) in &spec.drives {
        let k = names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| name_error(file, "drive joint", name, "a moving joint of the chain"))?;
        links[k].drive = *drive;
    }
    let tool = match frame.get(spec.tool.as_str()) {
        Some(&(Some(_), placement)) => placement,
        _ => {
            let expected = "a link moved by at least one joint";
            return Err(name_error(file, "tool link", &spec.tool, expected));
        }
    };
    Ok(Built { links, names, tool })
}
