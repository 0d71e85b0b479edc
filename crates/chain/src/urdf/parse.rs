//! The URDF's links and joints as written (f64), read with roxmltree.

use std::string::{String, ToString};
use std::vec::Vec;

use roxmltree::Node;

use crate::error::{ChainError, Result};
use crate::inertia::SpatialInertia;
use crate::model::JointLimits;
use crate::spatial::Placement;

/// A `<link>`: its name, line and inertial (about the link frame's origin).
#[derive(Debug, Clone)]
pub(crate) struct RawLink {
    pub(crate) name: String,
    pub(crate) inertial: Option<SpatialInertia<f64>>,
}

/// A `<joint>` as written.
#[derive(Debug, Clone)]
pub(crate) struct RawJoint {
    pub(crate) name: String,
    pub(crate) line: u32,
    pub(crate) kind: String,
    pub(crate) parent: String,
    pub(crate) child: String,
    pub(crate) origin: Placement<f64>,
    pub(crate) axis: [f64; 3],
    pub(crate) limits: JointLimits<f64>,
    pub(crate) mimic: Option<String>,
}

/// The robot's links and joints (direct children of `<robot>` only, so that the joints of
/// `<transmission>` and `<gazebo>` blocks are not mistaken for kinematic ones).
#[derive(Debug, Clone)]
pub(crate) struct RawRobot {
    pub(crate) links: Vec<RawLink>,
    pub(crate) joints: Vec<RawJoint>,
}

/// Where the reader is: the file name and the document (for line numbers).
struct Ctx<'a, 'input> {
    file: &'a str,
    doc: &'a roxmltree::Document<'input>,
}

impl Ctx<'_, '_> {
    fn line(&self, node: Node<'_, '_>) -> u32 {
        self.doc.text_pos_at(node.range().start).row
    }

    fn malformed(
        &self,
        node: Node<'_, '_>,
        key: &'static str,
        value: &str,
        expected: &'static str,
    ) -> ChainError {
        let element = match node.tag_name().name() {
            "link" => "link",
            "joint" => "joint",
            "origin" => "origin",
            "axis" => "axis",
            "limit" => "limit",
            "mass" => "mass",
            "inertia" => "inertia",
            "inertial" => "inertial",
            "parent" => "parent",
            "child" => "child",
            "mimic" => "mimic",
            _ => "robot",
        };
        ChainError::Malformed {
            file: self.file.to_string(),
            line: self.line(node),
            element,
            key,
            value: value.to_string(),
            expected,
        }
    }

    fn attr<'n>(&self, node: Node<'n, '_>, key: &'static str) -> Result<&'n str> {
        node.attribute(key)
            .ok_or_else(|| self.malformed(node, key, "", "the attribute"))
    }

    fn number(&self, node: Node<'_, '_>, key: &'static str, default: Option<f64>) -> Result<f64> {
        match (node.attribute(key), default) {
            (None, Some(d)) => Ok(d),
            (None, None) => Err(self.malformed(node, key, "", "a number")),
            (Some(text), _) => match text.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(self.malformed(node, key, text, "a finite number")),
            },
        }
    }

    fn triple(&self, node: Node<'_, '_>, key: &'static str, default: [f64; 3]) -> Result<[f64; 3]> {
        let Some(text) = node.attribute(key) else {
            return Ok(default);
        };
        let bad = || self.malformed(node, key, text, "three finite numbers");
        let mut out = [0.0; 3];
        let mut parts = text.split_whitespace();
        for v in &mut out {
            *v = parts
                .next()
                .and_then(|p| p.parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(bad)?;
        }
        if parts.next().is_some() {
            return Err(bad());
        }
        Ok(out)
    }

    fn origin(&self, parent: Node<'_, '_>) -> Result<Placement<f64>> {
        let Some(o) = child(parent, "origin") else {
            return Ok(Placement::identity());
        };
        let xyz = self.triple(o, "xyz", [0.0; 3])?;
        Ok(Placement::from_xyz_rpy(
            xyz,
            self.triple(o, "rpy", [0.0; 3])?,
        ))
    }

    fn link(&self, node: Node<'_, '_>) -> Result<RawLink> {
        let name = self.attr(node, "name")?.to_string();
        let inertial = match child(node, "inertial") {
            None => None,
            Some(inertial) => Some(self.inertial(inertial)?),
        };
        Ok(RawLink { name, inertial })
    }

    fn inertial(&self, node: Node<'_, '_>) -> Result<SpatialInertia<f64>> {
        let origin = self.origin(node)?;
        let mass_node = child(node, "mass")
            .ok_or_else(|| self.malformed(node, "mass", "", "a <mass> element"))?;
        let mass = self.number(mass_node, "value", None)?;
        if mass < 0.0 {
            return Err(self.malformed(
                mass_node,
                "value",
                &mass.to_string(),
                "a non-negative mass, kg",
            ));
        }
        let i = child(node, "inertia")
            .ok_or_else(|| self.malformed(node, "inertia", "", "an <inertia> element"))?;
        let [xx, xy, xz, yy, yz, zz] =
            ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"].map(|k| self.number(i, k, None));
        let (xx, xy, xz, yy, yz, zz) = (xx?, xy?, xz?, yy?, yz?, zz?);
        let inertia = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]];
        Ok(SpatialInertia::from_com(
            mass,
            origin.translation,
            &origin.rotation,
            &inertia,
        ))
    }

    fn joint(&self, node: Node<'_, '_>) -> Result<RawJoint> {
        let name = self.attr(node, "name")?.to_string();
        let kind = self.attr(node, "type")?.to_string();
        let link_of = |tag: &'static str| -> Result<String> {
            let n = child(node, tag)
                .ok_or_else(|| self.malformed(node, tag, "", "a <parent>/<child> element"))?;
            Ok(self.attr(n, "link")?.to_string())
        };
        let (parent, child_link) = (link_of("parent")?, link_of("child")?);
        let axis = match child(node, "axis") {
            Some(a) => self.triple(a, "xyz", [1.0, 0.0, 0.0])?,
            None => [1.0, 0.0, 0.0],
        };
        let inf = f64::INFINITY;
        let limits = match (child(node, "limit"), kind.as_str()) {
            (_, "continuous") | (None, _) => JointLimits {
                lower: -inf,
                upper: inf,
                velocity: inf,
                effort: inf,
            },
            (Some(l), _) => JointLimits {
                lower: self.number(l, "lower", Some(0.0))?,
                upper: self.number(l, "upper", Some(0.0))?,
                velocity: self.number(l, "velocity", Some(inf))?,
                effort: self.number(l, "effort", Some(inf))?,
            },
        };
        let mimic = match child(node, "mimic") {
            Some(m) => Some(self.attr(m, "joint")?.to_string()),
            None => None,
        };
        let (line, origin) = (self.line(node), self.origin(node)?);
        Ok(RawJoint {
            name,
            line,
            kind,
            parent,
            child: child_link,
            origin,
            axis,
            limits,
            mimic,
        })
    }
}

fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == tag)
}

/// Reads the links and joints of a URDF document.
pub(crate) fn parse(text: &str, file: &str) -> Result<RawRobot> {
    let doc = roxmltree::Document::parse(text).map_err(|e| ChainError::Xml {
        file: file.to_string(),
        message: e.to_string(),
    })?;
    let ctx = Ctx { file, doc: &doc };
    let robot = doc.root_element();
    if robot.tag_name().name() != "robot" {
        return Err(ctx.malformed(robot, "root element", robot.tag_name().name(), "<robot>"));
    }
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for node in robot.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "link" => links.push(ctx.link(node)?),
            "joint" => joints.push(ctx.joint(node)?),
            _ => {}
        }
    }
    Ok(RawRobot { links, joints })
}
