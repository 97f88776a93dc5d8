//! The checks that need the whole file (names, the tree, mimics), each
//! pointing at the element at fault, and the build into a [`Model`].
//!
//! `ModelBuilder::build` checks the same things again, without locations;
//! doing them here first means a user sees `robot.urdf:41:9`, not only a name.

use super::read::{RawJoint, RawRobot, Source};
use crate::error::{Error, Result};
use crate::model::{Model, ModelBuilder};
use std::collections::HashMap;

/// How many names an error message lists at most.
const LIST_MAX: usize = 10;

fn quoted_list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<&str> = names.collect();
    let mut s = names
        .iter()
        .take(LIST_MAX)
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ");
    if names.len() > LIST_MAX {
        s.push_str(&format!(", ... ({} in all)", names.len()));
    }
    s
}

/// Follows `next` pointers from every node; returns a cycle (its nodes in
/// pointer order) if there is one. Linear: each node is walked once.
fn find_cycle(next: &[Option<usize>]) -> Option<Vec<usize>> {
    // 0: not seen, 1: on the current walk, 2: known to end outside any cycle.
    let mut state = vec![0u8; next.len()];
    let mut path = Vec::new();
    for start in 0..next.len() {
        path.clear();
        let mut n = start;
        loop {
            match state[n] {
                2 => break,
                1 => {
                    let at = path.iter().position(|&p| p == n).expect("n is on the walk");
                    return Some(path[at..].to_vec());
                }
                _ => {
                    state[n] = 1;
                    path.push(n);
                    match next[n] {
                        Some(m) => n = m,
                        None => break,
                    }
                }
            }
        }
        for &p in &path {
            state[p] = 2;
        }
    }
    None
}

/// Checks the tree and mimics, then builds the model.
pub(super) fn build(src: &Source, robot: RawRobot) -> Result<Model> {
    let line = |at: usize| src.location(at).line;
    let mut link_by_name: HashMap<&str, usize> = HashMap::with_capacity(robot.links.len());
    for (i, l) in robot.links.iter().enumerate() {
        if let Some(&first) = link_by_name.get(l.link.name.as_str()) {
            src.report(src.error(
                l.at,
                format!(
                    "duplicate link name '{}' (first defined on line {})",
                    l.link.name,
                    line(robot.links[first].at)
                ),
            ))?;
            continue;
        }
        link_by_name.insert(&l.link.name, i);
    }
    let mut joint_by_name: HashMap<&str, usize> = HashMap::with_capacity(robot.joints.len());
    let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut parent_link: Vec<Option<usize>> = vec![None; robot.links.len()];
    for (j, js) in robot.joints.iter().enumerate() {
        if let Some(&first) = joint_by_name.get(js.spec.name.as_str()) {
            src.report(src.error(
                js.at,
                format!(
                    "duplicate joint name '{}' (first defined on line {})",
                    js.spec.name,
                    line(robot.joints[first].at)
                ),
            ))?;
            continue;
        }
        joint_by_name.insert(&js.spec.name, j);
        let parent = link_by_name.get(js.spec.parent.as_str()).copied();
        let child = link_by_name.get(js.spec.child.as_str()).copied();
        if parent.is_none() {
            src.report(src.error(
                js.parent_at,
                format!(
                    "joint '{}': parent link '{}' does not exist{}",
                    js.spec.name,
                    js.spec.parent,
                    did_you_mean(&js.spec.parent, link_by_name.keys())
                ),
            ))?;
        }
        if child.is_none() {
            src.report(src.error(
                js.child_at,
                format!(
                    "joint '{}': child link '{}' does not exist{}",
                    js.spec.name,
                    js.spec.child,
                    did_you_mean(&js.spec.child, link_by_name.keys())
                ),
            ))?;
        }
        let (Some(p), Some(c)) = (parent, child) else {
            continue;
        };
        if let Some(other) = parent_joint[c] {
            let o = &robot.joints[other];
            src.report(src.error(
                js.child_at,
                format!(
                    "link '{}' is the child of two joints, '{}' (line {}) and '{}'",
                    js.spec.child,
                    o.spec.name,
                    line(o.at),
                    js.spec.name
                ),
            ))?;
            continue;
        }
        parent_joint[c] = Some(j);
        parent_link[c] = Some(p);
    }
    // A joint left out for an error of its own may name missing links too.
    for (joint, which, link, at) in &src.dropped_joint_links {
        if !link_by_name.contains_key(link.as_str()) {
            src.report(src.error(
                *at,
                format!(
                    "joint '{joint}': {which} link '{link}' does not exist{}",
                    did_you_mean(link, link_by_name.keys())
                ),
            ))?;
        }
    }
    if let Some(cycle) = find_cycle(&parent_link) {
        // The walk went child to parent; show it parent to child.
        let mut links: Vec<&str> = cycle
            .iter()
            .rev()
            .map(|&l| robot.links[l].link.name.as_str())
            .collect();
        links.push(links[0]);
        let joints: Vec<usize> = cycle
            .iter()
            .rev()
            .map(|&l| parent_joint[l].expect("links on a cycle have parents"))
            .collect();
        let last = *joints.iter().max().expect("a cycle has joints");
        src.report(src.error(
            robot.joints[last].at,
            format!(
                "the joints {} form a cycle ({}); a URDF must be a tree",
                quoted_list(joints.iter().map(|&j| robot.joints[j].spec.name.as_str())),
                links.join(" -> ")
            ),
        ))?;
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    // In check mode, a joint left out for an error of its own would make its
    // child look like a second root: the roots are checked only on a whole tree.
    let whole = src.collected.as_ref().is_none_or(|c| c.borrow().is_empty());
    if roots.len() > 1 && whole {
        src.report(src.error(
            robot.links[roots[1]].at,
            format!(
                "{} root links (links that are no joint's child): {}; a URDF has exactly one",
                if roots.len() == 2 { "two" } else { "several" },
                quoted_list(roots.iter().map(|&l| robot.links[l].link.name.as_str()))
            ),
        ))?;
    }
    check_mimics(src, &robot.joints, &joint_by_name)?;
    // In check mode, stop here when anything was wrong: the tree is not whole.
    if let Some(first) = src
        .collected
        .as_ref()
        .and_then(|c| c.borrow().first().cloned())
    {
        return Err(first);
    }

    let mut b = ModelBuilder::new(robot.name.clone());
    for l in robot.links {
        b.add_link(l.link, true);
    }
    for js in robot.joints {
        b.add_joint(js.spec);
    }
    b.build().map_err(|e| {
        let message = match e {
            Error::InvalidModel(m) => m,
            other => other.to_string(),
        };
        src.error(robot.at, message)
    })
}

fn check_mimics(src: &Source, joints: &[RawJoint], by_name: &HashMap<&str, usize>) -> Result<()> {
    let mut follows: Vec<Option<usize>> = vec![None; joints.len()];
    for (j, js) in joints.iter().enumerate() {
        let Some((name, _, _)) = &js.spec.mimic else {
            continue;
        };
        let Some(&f) = by_name.get(name.as_str()) else {
            if src.dropped_joints.contains(name) {
                continue; // already reported
            }
            src.report(src.error(
                js.mimic_at,
                format!(
                    "joint '{}' mimics joint '{name}', which does not exist{}",
                    js.spec.name,
                    did_you_mean(name, by_name.keys())
                ),
            ))?;
            continue;
        };
        let ft = joints[f].spec.joint_type;
        if ft.dof() != 1 {
            src.report(src.error(
                js.mimic_at,
                format!(
                    "joint '{}' mimics '{name}', a {} joint, which has no single variable to follow",
                    js.spec.name,
                    ft.name()
                ),
            ))?;
            continue;
        }
        if js.spec.joint_type.dof() != 1 {
            src.report(src.error(
                js.mimic_at,
                format!(
                    "joint '{}' is {} and cannot mimic another joint",
                    js.spec.name,
                    js.spec.joint_type.name()
                ),
            ))?;
            continue;
        }
        follows[j] = Some(f);
    }
    if let Some(cycle) = find_cycle(&follows) {
        let mut names: Vec<&str> = cycle
            .iter()
            .map(|&j| joints[j].spec.name.as_str())
            .collect();
        names.push(names[0]);
        src.report(src.error(
            joints[cycle[0]].mimic_at,
            format!(
                "mimic cycle: {} (each follows the next); one of them must be a free joint",
                names.join(" -> ")
            ),
        ))?;
    }
    Ok(())
}

/// ` (did you mean 'NAME'?)` for the closest of `known`, or nothing.
fn did_you_mean<'a>(name: &str, known: impl Iterator<Item = &'a &'a str>) -> String {
    crate::frontend::xacro::suggest(name, known)
        .map(|s| format!(" (did you mean '{s}'?)"))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::find_cycle;

    #[test]
    fn finds_cycles_and_only_cycles() {
        assert_eq!(find_cycle(&[None, Some(0), Some(1)]), None);
        assert_eq!(find_cycle(&[Some(0)]), Some(vec![0]));
        let c = find_cycle(&[None, Some(2), Some(3), Some(1), Some(3)]).unwrap();
        assert_eq!(c, vec![1, 2, 3]);
    }
}
