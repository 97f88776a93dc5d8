//! The model's tree read downwards: the joints leaving each link.

use super::Model;
use crate::ids::JointId;

impl Model {
    /// The joints whose parent is each link, indexed by link (`[l.index()]`
    /// lists link `l`'s child joints in [`Model::joints`] order): the tree
    /// walked from the root down, as `fwdkin info` draws it.
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// let children = m.child_joints();
    /// assert_eq!(children.len(), m.links().len());
    /// // A serial chain: every link but the last has one child joint.
    /// let root = m.link_id("link0").unwrap();
    /// let below = &children[root.index()];
    /// assert_eq!(below.len(), 1);
    /// assert_eq!(m.joint(below[0]).unwrap().parent(), root);
    /// ```
    #[must_use]
    pub fn child_joints(&self) -> Vec<Vec<JointId>> {
        let mut children: Vec<Vec<JointId>> = vec![Vec::new(); self.links().len()];
        for (j, id) in self.joint_ids().enumerate() {
            children[self.joints[j].parent].push(id);
        }
        children
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_branching_tree_lists_both_branches_under_their_parent() {
        let urdf = r#"<robot name="y">
            <link name="base"/><link name="left"/><link name="right"/><link name="tip"/>
            <joint name="l" type="fixed"><parent link="base"/><child link="left"/></joint>
            <joint name="r" type="fixed"><parent link="base"/><child link="right"/></joint>
            <joint name="t" type="fixed"><parent link="right"/><child link="tip"/></joint>
        </robot>"#;
        let m = crate::frontend::urdf::load_str(urdf, None).unwrap();
        let c = m.child_joints();
        let name = |j: &crate::JointId| m.joint(*j).unwrap().name.as_str();
        let link = |n: &str| m.link_id(n).unwrap().index();
        assert_eq!(
            c[link("base")].iter().map(name).collect::<Vec<_>>(),
            ["l", "r"]
        );
        assert_eq!(c[link("right")].iter().map(name).collect::<Vec<_>>(), ["t"]);
        assert!(c[link("left")].is_empty() && c[link("tip")].is_empty());
    }
}
