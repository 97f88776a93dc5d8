//! Building a [`Model`]: what front ends say about links, joints and frames,
//! checked and put in topological order.

use super::*;
use crate::elementary::ConstTransform;
use crate::error::{Error, Result};
use crate::expr::Params;
use crate::pose::{norm, Pose, Vec3};
use std::collections::HashMap;

/// What a front end says about one joint; see [`ModelBuilder::add_joint`].
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Unique name.
    pub name: String,
    /// Kind of motion.
    pub joint_type: JointType,
    /// Parent link name.
    pub parent: String,
    /// Child link name.
    pub child: String,
    /// `parent_T_joint` at zero motion.
    pub origin: ConstTransform,
    /// Axis in the joint frame; normalised by the builder (a zero axis on a moving joint is an error).
    pub axis: Vec3,
    /// Limits on the (first) variable.
    pub limits: Option<Limits>,
    /// Offset added to the (possibly flipped) variable.
    pub offset: f64,
    /// Negate the variable.
    pub flip: bool,
    /// `(followed joint name, multiplier, offset)`.
    pub mimic: Option<(String, f64, f64)>,
    /// Data for other tools.
    pub extras: JointExtras,
}

impl JointSpec {
    /// A joint with no limits, offset, flip or mimic.
    pub fn new(
        name: impl Into<String>,
        joint_type: JointType,
        parent: impl Into<String>,
        child: impl Into<String>,
        origin: ConstTransform,
        axis: Vec3,
    ) -> JointSpec {
        JointSpec {
            name: name.into(),
            joint_type,
            parent: parent.into(),
            child: child.into(),
            origin,
            axis,
            limits: None,
            offset: 0.0,
            flip: false,
            mimic: None,
            extras: JointExtras::default(),
        }
    }

    /// The same joint with limits.
    pub fn with_limits(mut self, lower: f64, upper: f64) -> JointSpec {
        self.limits = Some(Limits { lower, upper });
        self
    }
}

/// Builds a [`Model`]: add links, joints and frames in any order; `build`
/// checks the tree and orders it.
#[derive(Clone, Debug, Default)]
pub struct ModelBuilder {
    name: String,
    links: Vec<Link>,
    link_frames: Vec<bool>,
    joints: Vec<JointSpec>,
    frames: Vec<(String, String, ConstTransform)>,
    base: ConstTransform,
    params: Params,
    unbound: Vec<String>,
}

impl ModelBuilder {
    /// A builder for a model called `name`.
    pub fn new(name: impl Into<String>) -> Self {
        ModelBuilder {
            name: name.into(),
            ..Default::default()
        }
    }

    /// Adds a link. With `frame`, the link's own frame is a named frame of
    /// the model (the usual case); without, the link is internal (a screw
    /// model's links, an ETS chain's intermediate bodies).
    pub fn add_link(&mut self, link: Link, frame: bool) -> &mut Self {
        self.links.push(link);
        self.link_frames.push(frame);
        self
    }

    /// Adds a link with only a name, its frame named after it.
    pub fn add_named_link(&mut self, name: impl Into<String>) -> &mut Self {
        self.add_link(
            Link {
                name: name.into(),
                ..Default::default()
            },
            true,
        )
    }

    /// Adds a joint. Joints with variables get them in the order they are added.
    pub fn add_joint(&mut self, joint: JointSpec) -> &mut Self {
        self.joints.push(joint);
        self
    }

    /// Adds a named frame fixed to the link called `link`.
    pub fn add_frame(
        &mut self,
        name: impl Into<String>,
        link: impl Into<String>,
        placement: ConstTransform,
    ) -> &mut Self {
        self.frames.push((name.into(), link.into(), placement));
        self
    }

    /// Sets `world_T_root`.
    pub fn set_base(&mut self, base: ConstTransform) -> &mut Self {
        self.base = base;
        self
    }

    /// Records the parameter values used to value the constant transforms,
    /// and the parameters that have none.
    pub fn set_params(&mut self, params: Params, unbound: Vec<String>) -> &mut Self {
        self.params = params;
        for u in unbound {
            self.note_unbound(u);
        }
        self
    }

    /// Records a parameter that has no value.
    pub fn note_unbound(&mut self, name: impl Into<String>) -> &mut Self {
        let name = name.into();
        if !self.unbound.contains(&name) {
            self.unbound.push(name);
        }
        self
    }

    /// Checks the tree and builds the model.
    ///
    /// Errors: duplicate link, joint or frame names; a joint whose parent or
    /// child link does not exist; a link that is the child of two joints; no
    /// root or several roots; a cycle; a zero or non-finite axis on a moving
    /// joint; non-finite numbers; limits with `lower > upper`; a mimic of a
    /// missing joint, of a joint with several variables, or a mimic cycle.
    pub fn build(&self) -> Result<Model> {
        let invalid = |m: String| Err(Error::InvalidModel(m));
        // Links by name.
        let mut link_by_name: HashMap<&str, usize> = HashMap::new();
        for (i, l) in self.links.iter().enumerate() {
            if link_by_name.insert(l.name.as_str(), i).is_some() {
                return invalid(format!("duplicate link name '{}'", l.name));
            }
        }
        if self.links.is_empty() {
            return invalid("the model has no links".into());
        }
        // Joints: names, parent/child, axes.
        let mut joint_by_name: HashMap<&str, usize> = HashMap::new();
        let mut parent_joint_of: Vec<Option<usize>> = vec![None; self.links.len()];
        let mut ends = Vec::with_capacity(self.joints.len());
        for (j, js) in self.joints.iter().enumerate() {
            if joint_by_name.insert(js.name.as_str(), j).is_some() {
                return invalid(format!("duplicate joint name '{}'", js.name));
            }
            let Some(&p) = link_by_name.get(js.parent.as_str()) else {
                return invalid(format!(
                    "joint '{}': parent link '{}' does not exist",
                    js.name, js.parent
                ));
            };
            let Some(&c) = link_by_name.get(js.child.as_str()) else {
                return invalid(format!(
                    "joint '{}': child link '{}' does not exist",
                    js.name, js.child
                ));
            };
            if let Some(other) = parent_joint_of[c] {
                return invalid(format!(
                    "link '{}' is the child of two joints, '{}' and '{}'",
                    js.child, self.joints[other].name, js.name
                ));
            }
            parent_joint_of[c] = Some(j);
            if !js.origin.value.is_finite() {
                return invalid(format!("joint '{}': origin is not finite", js.name));
            }
            if !js.offset.is_finite() {
                return invalid(format!("joint '{}': offset is not finite", js.name));
            }
            if let Some(l) = js.limits {
                if !l.lower.is_finite() || !l.upper.is_finite() || l.lower > l.upper {
                    return invalid(format!(
                        "joint '{}': limits [{}, {}] are not an interval",
                        js.name, l.lower, l.upper
                    ));
                }
            }
            if let JointType::Helical { pitch } = js.joint_type {
                if !pitch.is_finite() {
                    return invalid(format!("joint '{}': pitch is not finite", js.name));
                }
            }
            ends.push((p, c));
        }
        // Root: the one link that is no joint's child.
        let roots: Vec<usize> = (0..self.links.len())
            .filter(|&l| parent_joint_of[l].is_none())
            .collect();
        if roots.len() != 1 {
            return if roots.is_empty() {
                invalid("no root link: every link is a joint's child (a cycle)".into())
            } else {
                invalid(format!(
                    "several root links (links that are no joint's child): {}",
                    roots
                        .iter()
                        .map(|&l| self.links[l].name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            };
        }
        // Topological order: depth-first from the root, children in joint order.
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); self.links.len()];
        for (j, &(p, _)) in ends.iter().enumerate() {
            children[p].push(j);
        }
        let mut link_order = Vec::with_capacity(self.links.len());
        let mut joint_order = Vec::with_capacity(self.joints.len());
        let mut stack = vec![(roots[0], None::<usize>)];
        while let Some((l, via)) = stack.pop() {
            link_order.push(l);
            if let Some(j) = via {
                joint_order.push(j);
            }
            for &j in children[l].iter().rev() {
                stack.push((ends[j].1, Some(j)));
            }
        }
        if link_order.len() != self.links.len() {
            let reached: std::collections::HashSet<usize> = link_order.iter().copied().collect();
            let lost = (0..self.links.len())
                .find(|l| !reached.contains(l))
                .expect("some link was not reached");
            return invalid(format!(
                "link '{}' is on a cycle of joints, not connected to the root '{}'",
                self.links[lost].name, self.links[roots[0]].name
            ));
        }
        let mut new_link = vec![0; self.links.len()];
        for (n, &l) in link_order.iter().enumerate() {
            new_link[l] = n;
        }
        let mut new_joint = vec![0; self.joints.len()];
        for (n, &j) in joint_order.iter().enumerate() {
            new_joint[j] = n;
        }
        // Joints in topological order, variables in declaration order.
        let mut joints: Vec<Joint> = Vec::with_capacity(self.joints.len());
        for &j in &joint_order {
            let js = &self.joints[j];
            let moving = !matches!(
                js.joint_type,
                JointType::Fixed | JointType::Floating | JointType::Ball | JointType::Free
            );
            let axis = if moving {
                let n = norm(js.axis);
                if !n.is_finite() || js.axis.iter().any(|v| !v.is_finite()) {
                    return invalid(format!("joint '{}': axis is not finite", js.name));
                }
                if n < 1e-12 {
                    return invalid(format!("joint '{}': zero axis on a moving joint", js.name));
                }
                [js.axis[0] / n, js.axis[1] / n, js.axis[2] / n]
            } else {
                [1.0, 0.0, 0.0]
            };
            let mimic = match &js.mimic {
                None => None,
                Some((name, multiplier, offset)) => {
                    let Some(&f) = joint_by_name.get(name.as_str()) else {
                        return invalid(format!(
                            "joint '{}' mimics joint '{}', which does not exist",
                            js.name, name
                        ));
                    };
                    if self.joints[f].joint_type.dof() != 1 {
                        return invalid(format!(
                            "joint '{}' mimics joint '{}', which has no single variable",
                            js.name, name
                        ));
                    }
                    if js.joint_type.dof() != 1 {
                        return invalid(format!(
                            "joint '{}' is {} and cannot mimic another joint",
                            js.name,
                            js.joint_type.name()
                        ));
                    }
                    if !multiplier.is_finite() || !offset.is_finite() {
                        return invalid(format!(
                            "joint '{}': mimic multiplier or offset is not finite",
                            js.name
                        ));
                    }
                    Some(Mimic {
                        joint: new_joint[f],
                        multiplier: *multiplier,
                        offset: *offset,
                    })
                }
            };
            joints.push(Joint {
                name: js.name.clone(),
                joint_type: js.joint_type,
                parent: new_link[ends[j].0],
                child: new_link[ends[j].1],
                origin: js.origin.clone(),
                axis,
                limits: if js.joint_type == JointType::Continuous {
                    None
                } else {
                    js.limits
                },
                offset: js.offset,
                flip: js.flip,
                mimic,
                variable: None,
                velocity: None,
                extras: js.extras.clone(),
            });
        }
        // Mimic cycles.
        for start in 0..joints.len() {
            let mut j = start;
            let mut steps = 0;
            while let Some(m) = joints[j].mimic {
                j = m.joint;
                steps += 1;
                if steps > joints.len() {
                    return invalid(format!(
                        "mimic cycle through joint '{}'",
                        joints[start].name
                    ));
                }
            }
        }
        check_mimic_compositions(&joints)?;
        // Variables in declaration order.
        let mut variables = Vec::new();
        let mut nv = 0;
        for (j, js) in self.joints.iter().enumerate() {
            let nj = new_joint[j];
            if js.mimic.is_some() || js.joint_type.dof() == 0 {
                continue;
            }
            joints[nj].variable = Some(variables.len());
            joints[nj].velocity = Some(nv);
            nv += js.joint_type.nv();
            match js.joint_type {
                JointType::Ball | JointType::Free => {
                    let names: &[&str] = if js.joint_type == JointType::Ball {
                        &["qw", "qx", "qy", "qz"]
                    } else {
                        &["x", "y", "z", "qw", "qx", "qy", "qz"]
                    };
                    for (c, s) in names.iter().enumerate() {
                        variables.push(Variable {
                            name: format!("{}/{s}", js.name),
                            joint: nj,
                            component: c,
                            limits: None,
                            angular: false,
                        });
                    }
                }
                JointType::Floating => {
                    for (c, s) in ["x", "y", "z", "roll", "pitch", "yaw"].iter().enumerate() {
                        variables.push(Variable {
                            name: format!("{}/{s}", js.name),
                            joint: nj,
                            component: c,
                            limits: None,
                            angular: c >= 3,
                        });
                    }
                }
                JointType::Planar => {
                    for (c, s) in ["x", "y", "theta"].iter().enumerate() {
                        variables.push(Variable {
                            name: format!("{}/{s}", js.name),
                            joint: nj,
                            component: c,
                            limits: None,
                            angular: c == 2,
                        });
                    }
                }
                t => variables.push(Variable {
                    name: js.name.clone(),
                    joint: nj,
                    component: 0,
                    limits: joints[nj].limits,
                    angular: t.is_angular(),
                }),
            }
        }
        // Links.
        let mut links: Vec<Link> = link_order.iter().map(|&l| self.links[l].clone()).collect();
        for (n, link) in links.iter_mut().enumerate() {
            link.parent_joint = parent_joint_of[link_order[n]].map(|j| new_joint[j]);
        }
        // Frames: link frames first (topological order), then the named ones.
        let mut frames = Vec::new();
        for (n, &l) in link_order.iter().enumerate() {
            if self.link_frames[l] {
                frames.push(Frame {
                    name: self.links[l].name.clone(),
                    link: n,
                    placement: ConstTransform::identity(),
                });
            }
        }
        for (name, link, placement) in &self.frames {
            let Some(&l) = link_by_name.get(link.as_str()) else {
                return invalid(format!("frame '{name}': link '{link}' does not exist"));
            };
            if !placement.value.is_finite() {
                return invalid(format!("frame '{name}': placement is not finite"));
            }
            frames.push(Frame {
                name: name.clone(),
                link: new_link[l],
                placement: placement.clone(),
            });
        }
        let mut frame_index = HashMap::new();
        for (i, f) in frames.iter().enumerate() {
            if frame_index.insert(f.name.clone(), i).is_some() {
                return invalid(format!("duplicate frame name '{}'", f.name));
            }
        }
        // A generated variable name (`float/x`) must not be another joint's.
        let mut variable_index = HashMap::new();
        for (i, v) in variables.iter().enumerate() {
            if let Some(other) = variable_index.insert(v.name.clone(), i) {
                let (a, b) = (&variables[other], v);
                let generated = |w: &Variable| joints[w.joint].name != w.name;
                let (gen, own) = if generated(a) { (a, b) } else { (b, a) };
                return invalid(format!(
                    "joint '{}' has the name of variable '{}' of {} joint '{}'; rename one of them",
                    joints[own.joint].name,
                    gen.name,
                    joints[gen.joint].joint_type.name(),
                    joints[gen.joint].name
                ));
            }
        }
        for j in &joints {
            if j.variable.is_none() && j.mimic.is_some() {
                if let Some(&i) = variable_index.get(&j.name) {
                    return invalid(format!(
                        "mimic joint '{}' has the name of variable '{}' of joint '{}'; rename one of them",
                        j.name, variables[i].name, joints[variables[i].joint].name
                    ));
                }
            }
        }
        if !self.base.value.is_finite() {
            return invalid("base transform is not finite".into());
        }
        check_reach(&self.base.value, &joints, &links, &frames)?;
        let model = Model {
            name: self.name.clone(),
            links,
            joints,
            frames,
            variables,
            base: self.base.clone(),
            params: self.params.clone(),
            unbound: self.unbound.clone(),
            frame_index,
            variable_index,
            nv,
            configurations: Vec::new(),
            equalities: Vec::new(),
            frame_aliases: Vec::new(),
            lineage: Default::default(),
        };
        Ok(model)
    }
}

/// A mimic chain is composed into one `a·q + b` (as the plan does): a
/// product of multipliers, or an offset, that overflows can give no finite
/// pose, whatever q. The error names the joint and the chain.
fn check_mimic_compositions(joints: &[Joint]) -> Result<()> {
    use crate::error::number;
    for joint in joints {
        let (mut a, mut b) = (1.0f64, 0.0f64);
        let mut chain = vec![joint.name.as_str()];
        let mut factors = Vec::new();
        let mut m = joint.mimic;
        while let Some(mm) = m {
            b = a.mul_add(mm.offset, b);
            a *= mm.multiplier;
            factors.push(number(mm.multiplier));
            chain.push(joints[mm.joint].name.as_str());
            m = joints[mm.joint].mimic;
        }
        if !(a.is_finite() && b.is_finite()) {
            return Err(Error::NotFinite(format!(
                "invalid model: joint '{}' follows the mimic chain {} with multipliers {}, \
                 whose product ({}) or offset ({}) is not finite",
                joint.name,
                chain.join(" → "),
                factors.join(" · "),
                number(a),
                number(b)
            )));
        }
        if let (Some(last), true) = (chain.last(), chain.len() > 1) {
            let root = joints.iter().find(|j| j.name == *last);
            if let Some(l) = root.and_then(|r| r.limits) {
                let reach = a.abs() * l.lower.abs().max(l.upper.abs()) + b.abs();
                if !reach.is_finite() {
                    return Err(Error::NotFinite(format!(
                        "invalid model: joint '{}' follows '{}' with multiplier {}: \
                         within the limits [{}, {}] its value is not finite",
                        joint.name,
                        last,
                        number(a),
                        number(l.lower),
                        number(l.upper)
                    )));
                }
            }
        }
    }
    Ok(())
}

/// The length of `v`, without overflow in the squares.
fn safe_norm(v: Vec3) -> f64 {
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * norm([v[0] / m, v[1] / m, v[2] / m])
}

/// Origins (and prismatic travel within limits) that add up past the range
/// of f64 give no finite pose: a bound on each link's distance from the
/// world origin, `|base| + Σ |origin| + Σ travel`, must stay finite. The
/// error names the first joint (or frame) where it overflows.
fn check_reach(base: &Pose, joints: &[Joint], links: &[Link], frames: &[Frame]) -> Result<()> {
    use crate::error::number;
    let mut reach = vec![0.0f64; links.len()];
    reach[0] = safe_norm(base.translation);
    for j in joints {
        let origin = safe_norm(j.origin.value.translation);
        let travel = match (j.joint_type, j.limits) {
            (JointType::Prismatic, Some(l)) => l.lower.abs().max(l.upper.abs()),
            _ => 0.0,
        };
        let r = reach[j.parent] + origin + travel;
        if !r.is_finite() {
            return Err(Error::NotFinite(format!(
                "invalid model: joint '{}': its origin ({} m from its parent{}) puts link '{}' \
                 out of the range of f64 ({} m from the world origin before it)",
                j.name,
                number(origin),
                if travel > 0.0 {
                    format!(", plus {} m of travel", number(travel))
                } else {
                    String::new()
                },
                links[j.child].name,
                number(reach[j.parent])
            )));
        }
        reach[j.child] = r;
    }
    for f in frames {
        let r = reach[f.link] + safe_norm(f.placement.value.translation);
        if !r.is_finite() {
            return Err(Error::NotFinite(format!(
                "invalid model: frame '{}': its placement puts it out of the range of f64",
                f.name
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_link_tree() -> ModelBuilder {
        let mut b = ModelBuilder::new("t");
        b.add_named_link("tip")
            .add_named_link("base")
            .add_named_link("mid");
        // Declared child-first, to check the topological ordering.
        b.add_joint(JointSpec::new(
            "j2",
            JointType::Prismatic,
            "mid",
            "tip",
            ConstTransform::from_pose(Pose::trans(1.0, 0.0, 0.0)),
            [0.0, 0.0, 2.0],
        ));
        b.add_joint(JointSpec::new(
            "j1",
            JointType::Revolute,
            "base",
            "mid",
            ConstTransform::identity(),
            [0.0, 0.0, 1.0],
        ));
        b
    }

    #[test]
    fn orders_links_topologically_and_variables_by_declaration() {
        let m = two_link_tree().build().unwrap();
        let names: Vec<&str> = m.links().iter().map(|l| l.name.as_str()).collect();
        assert_eq!(names, ["base", "mid", "tip"]);
        assert_eq!(m.joints()[0].name, "j1");
        assert_eq!(m.variable_names(), ["j2", "j1"]);
        assert_eq!(m.joints()[1].axis, [0.0, 0.0, 1.0], "axis normalised");
        for (j, joint) in m.joints().iter().enumerate() {
            assert_eq!(joint.child, j + 1);
        }
    }

    #[test]
    fn rejects_broken_trees() {
        let mut b = two_link_tree();
        b.add_joint(JointSpec::new(
            "j3",
            JointType::Fixed,
            "tip",
            "mid",
            ConstTransform::identity(),
            [0.0; 3],
        ));
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("child of two joints"), "{e}");

        let mut b = two_link_tree();
        b.add_named_link("orphan");
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("several root links"), "{e}");

        let mut b = ModelBuilder::new("z");
        b.add_named_link("a").add_named_link("b");
        b.add_joint(JointSpec::new(
            "j",
            JointType::Revolute,
            "a",
            "b",
            ConstTransform::identity(),
            [0.0; 3],
        ));
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("zero axis"), "{e}");
    }

    #[test]
    fn mimic_joint_is_no_variable_and_cycles_are_errors() {
        let mut b = two_link_tree();
        b.joints[0].mimic = Some(("j1".into(), 2.0, 0.5));
        let m = b.build().unwrap();
        assert_eq!(m.variable_names(), ["j1"]);
        let e = m.variable_id("j2").unwrap_err().to_string();
        assert!(e.contains("mimics 'j1'"), "{e}");
        let mut vals = [0.0; 2];
        m.joint_values(&[0.25], &mut vals);
        assert_eq!(vals, [0.25, 1.0]);

        let mut b = two_link_tree();
        b.joints[0].mimic = Some(("j1".into(), 1.0, 0.0));
        b.joints[1].mimic = Some(("j2".into(), 1.0, 0.0));
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("mimic cycle"), "{e}");
    }

    #[test]
    fn planar_basis_is_right_handed() {
        let (u, w) = planar_basis([0.0, 0.0, 1.0]);
        assert_eq!((u, w), ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]));
        let n = [0.0, 0.6, 0.8];
        let (u, w) = planar_basis(n);
        assert!((crate::pose::dot(crate::pose::cross(u, w), n) - 1.0).abs() < 1e-15);
    }
}
