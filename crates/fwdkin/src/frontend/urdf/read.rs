//! Reading a URDF's XML into links and joints, keeping the byte offset of
//! every element that a later check may have to point at.

use super::number::{parse_number, tokens};
use crate::diagnostic::Diagnostic;
use crate::elementary::{ConstTransform, Elementary};
use crate::error::{Error, Location, Result};
use crate::model::{
    Geometry, Inertial, JointExtras, JointSpec, JointType, Limits, Link, Material, Shape,
    SharedExtras,
};
use crate::pose::Pose;
use roxmltree::{Attribute, Document, Node};
use std::cell::OnceCell;

/// The text being read, its file name, and the warnings collected so far.
pub(super) struct Source<'a> {
    pub(super) text: &'a str,
    pub(super) file: Option<&'a str>,
    /// Byte offsets of line starts, built on the first warning (so many
    /// warnings stay linear in the file size).
    line_starts: OnceCell<Vec<usize>>,
    pub warnings: Vec<Diagnostic>,
    /// In check mode, every error found (reading goes on after each);
    /// `None` when loading (the first error ends it).
    pub collected: Option<std::cell::RefCell<Vec<Error>>>,
    /// In check mode, the joints whose type could not be read: they are
    /// built as fixed joints (so that their links are checked), and a mimic
    /// of one is no second problem.
    pub untyped_joints: std::collections::HashSet<String>,
    /// In check mode, whether a joint was left out (no name, no parent or
    /// child): its child then looks like a second root.
    pub left_out: bool,
    /// The text is xacro's output: a `${` or `$(` in it is literal (written
    /// as `$${` in the xacro file), not an unexpanded substitution.
    pub expanded: bool,
    /// How offsets in the tree being read map to offsets in `text` (the
    /// tree is of one piece of the file at a time, see [`read_robot`]).
    shift: std::cell::Cell<Shift>,
    /// The extras of the joint read last, shared by the next that has the same.
    last_extras: SharedExtras,
}

/// Where a piece of the file sits in the text it was parsed from: that text
/// is a copy of the root's start tag (`open` bytes long, from byte `root` of
/// the file), then the piece (`len` bytes from byte `start`), then the
/// root's end tag.
#[derive(Clone, Copy, Debug)]
struct Shift {
    open: usize,
    root: usize,
    start: usize,
    len: usize,
}

impl Shift {
    /// The whole file, parsed as it is.
    const WHOLE: Shift = Shift {
        open: 0,
        root: 0,
        start: 0,
        len: usize::MAX,
    };

    fn file_offset(self, offset: usize) -> usize {
        if offset < self.open {
            self.root + offset
        } else {
            self.start + (offset - self.open).min(self.len)
        }
    }
}

impl<'a> Source<'a> {
    pub fn new(text: &'a str, file: Option<&'a str>) -> Self {
        Source {
            text,
            file,
            line_starts: OnceCell::new(),
            warnings: Vec::new(),
            collected: None,
            untyped_joints: Default::default(),
            left_out: false,
            expanded: false,
            shift: std::cell::Cell::new(Shift::WHOLE),
            last_extras: SharedExtras::default(),
        }
    }

    /// The offset in the file of `offset` in the tree being read.
    pub fn pos(&self, offset: usize) -> usize {
        self.shift.get().file_offset(offset)
    }

    /// A source read in check mode: errors are collected, not returned.
    pub fn for_check(text: &'a str, file: Option<&'a str>) -> Self {
        let mut s = Self::new(text, file);
        s.collected = Some(Default::default());
        s
    }

    /// In check mode records `e` and returns `Ok` (the caller goes on with
    /// what it has); when loading returns `Err(e)`.
    pub fn report(&self, e: Error) -> Result<()> {
        match &self.collected {
            Some(c) => {
                c.borrow_mut().push(e);
                Ok(())
            }
            None => Err(e),
        }
    }

    /// How many errors check mode has recorded.
    fn errors(&self) -> usize {
        self.collected.as_ref().map_or(0, |c| c.borrow().len())
    }

    /// The location of byte `offset`.
    pub fn location(&self, offset: usize) -> Location {
        let starts = self.line_starts.get_or_init(|| {
            std::iter::once(0)
                .chain(self.text.match_indices('\n').map(|(i, _)| i + 1))
                .collect()
        });
        let offset = offset.min(self.text.len());
        let line = starts.partition_point(|&s| s <= offset);
        let start = starts[line - 1];
        let column = self
            .text
            .get(start..offset)
            .map(|s| s.chars().count())
            .unwrap_or_else(|| Location::from_offset(None, self.text, offset).column - 1)
            + 1;
        Location {
            file: self.file.map(str::to_string),
            line,
            column,
        }
    }

    /// A parse error at byte `offset`.
    pub fn error(&self, offset: usize, message: impl Into<String>) -> Error {
        Error::Parse {
            location: self.location(offset),
            message: one_line(&message.into()),
        }
    }

    /// Records a warning at byte `offset`.
    pub fn warn(&mut self, offset: usize, message: impl std::fmt::Display) {
        let subject = crate::frontend::xml::element_at(self.text, offset);
        let message = one_line(&message.to_string());
        self.warnings.push(Diagnostic::warning(
            Some(self.location(offset)),
            subject,
            message,
        ));
    }
}

/// Messages quote names and values from the file, which may hold newlines
/// (`&#10;`) or other control characters: escape them to keep one line.
fn one_line(s: &str) -> String {
    if !s.chars().any(char::is_control) {
        return s.to_string();
    }
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// `r`'s value; on an error, in check mode the error is recorded and
/// `fallback` returned (reading goes on, so that every problem of an element
/// is listed); when loading, the error.
fn keep<T>(src: &Source, r: Result<T>, fallback: T) -> Result<T> {
    match r {
        Ok(v) => Ok(v),
        Err(e) => {
            src.report(e)?;
            Ok(fallback)
        }
    }
}

/// A `<link>` as read, with where it is.
pub(super) struct RawLink {
    pub link: Link,
    pub at: usize,
}

/// A `<joint>` as read, with where its parts are.
pub(super) struct RawJoint {
    pub spec: JointSpec,
    pub places: JointPlaces,
}

/// Byte offsets of a joint's element and of its parts.
#[derive(Clone, Copy)]
pub(super) struct JointPlaces {
    pub at: usize,
    pub parent: usize,
    pub child: usize,
    pub mimic: usize,
    pub axis: usize,
    pub limit: usize,
}

/// The `<robot>`: its name, links and joints in file order, and where each
/// is (kept apart, so that the links and joints move into the model builder
/// as they are).
pub(super) struct RawRobot {
    pub name: String,
    pub at: usize,
    pub links: Vec<Link>,
    pub link_at: Vec<usize>,
    pub joints: Vec<JointSpec>,
    pub joint_at: Vec<JointPlaces>,
}

impl RawRobot {
    fn new(name: String, at: usize, links: usize, joints: usize) -> Self {
        // Sized once: a growing vector would hold up to twice its elements.
        RawRobot {
            name,
            at,
            links: Vec::with_capacity(links),
            link_at: Vec::with_capacity(links),
            joints: Vec::with_capacity(joints),
            joint_at: Vec::with_capacity(joints),
        }
    }

    fn push_link(&mut self, link: RawLink) {
        self.links.push(link.link);
        self.link_at.push(link.at);
    }
}

/// Bytes of the file parsed at a time (whole child elements of `<robot>`):
/// a tree of 64 KiB is about 0.4 MB, where one of the whole file would take
/// about 1.5 KB per link.
const PIECE_BYTES: usize = 64 * 1024;

/// Parses the XML and reads the `<robot>`, one piece of whole child
/// elements at a time (see [`crate::frontend::xml::outline`]); when that
/// fails in any way (the XML is not well-formed, the file is no URDF, a
/// problem stops the read), the whole file is parsed and read again, so that
/// what goes wrong is said exactly as of the whole document.
pub(super) fn read_robot(src: &mut Source) -> Result<RawRobot> {
    let text = src.text;
    if let Some(at) = super::nesting::too_deep(text, super::nesting::MAX_DEPTH) {
        return Err(src.error(
            at,
            format!(
                "elements nested more than {} deep; a URDF needs a handful",
                super::nesting::MAX_DEPTH
            ),
        ));
    }
    if let Some(outline) = crate::frontend::xml::outline(text, PIECE_BYTES, &["link", "joint"]) {
        let check = src.collected.is_some();
        if let Ok(Some(robot)) = read_pieces(src, &outline) {
            return Ok(robot);
        }
        // Start again: forget what the pieces recorded.
        src.warnings = Vec::new();
        if check {
            src.collected = Some(Default::default());
        }
        src.untyped_joints = Default::default();
        src.left_out = false;
    }
    src.shift.set(Shift::WHOLE);
    let doc = match Document::parse(text) {
        Ok(d) => d,
        Err(e) => return Err(xml_error(src, &e)),
    };
    reject_xacro(src, &doc, false)?;
    let root = doc.root_element();
    let (name, at) = robot_element(src, root)?;
    let count = |tag: &str| root.children().filter(|n| n.has_tag_name(tag)).count();
    let mut robot = RawRobot::new(name, at, count("link"), count("joint"));
    let mut materials = std::collections::HashMap::new();
    read_children(src, root, &mut robot, &mut materials)?;
    let robot = finish_robot(src, robot, &materials)?;
    if src.collected.is_some() {
        check_only(src, root);
    }
    Ok(robot)
}

/// [`read_robot`] one piece at a time: `Ok(None)` when a piece is not
/// well-formed or the root is not `<robot>` (the whole document says why).
fn read_pieces(
    src: &mut Source,
    outline: &crate::frontend::xml::Outline,
) -> Result<Option<RawRobot>> {
    let text = src.text;
    let open = &text[outline.root_tag.clone()];
    let close = format!("</{}>", &text[outline.root_name.clone()]);
    // The prolog and the root's start tag, closed.
    src.shift.set(Shift {
        open: 0,
        root: 0,
        start: 0,
        len: outline.root_tag.end,
    });
    let head = format!("{}{close}", &text[..outline.root_tag.end]);
    let Ok(doc) = Document::parse(&head) else {
        return Ok(None);
    };
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Ok(None);
    }
    reject_xacro(src, &doc, false)?;
    let (name, at) = robot_element(src, root)?;
    drop(doc);
    let mut robot = RawRobot::new(name, at, outline.counts[0], outline.counts[1]);
    let mut materials = std::collections::HashMap::new();
    // What only check reports comes after what reading reports, as when
    // the whole file is read.
    let mut late = Vec::new();
    let mut buf = String::new();
    let last = outline.pieces.len();
    for (k, piece) in outline.pieces.iter().chain([&outline.tail]).enumerate() {
        buf.clear();
        buf.push_str(open);
        buf.push_str(&text[piece.clone()]);
        if k < last {
            buf.push_str(&close);
        }
        src.shift.set(Shift {
            open: open.len(),
            root: outline.root_tag.start,
            start: piece.start,
            len: piece.len(),
        });
        let Ok(doc) = Document::parse(&buf) else {
            return Ok(None);
        };
        let root = doc.root_element();
        reject_xacro(src, &doc, true)?;
        read_children(src, root, &mut robot, &mut materials)?;
        if src.collected.is_some() {
            let reading = std::mem::take(&mut src.warnings);
            check_only(src, root);
            late.extend(std::mem::replace(&mut src.warnings, reading));
        }
    }
    src.shift.set(Shift::WHOLE);
    src.warnings.extend(late);
    finish_robot(src, robot, &materials).map(Some)
}

/// The `<robot>` element's name and offset; an error when the root is
/// another element or has no name.
fn robot_element(src: &Source, root: Node) -> Result<(String, usize)> {
    let at = src.pos(root.range().start);
    if root.tag_name().name() != "robot" {
        return Err(src.error(
            at,
            format!(
                "the root element is <{}>, not <robot>: this is not a URDF",
                root.tag_name().name()
            ),
        ));
    }
    Ok((required(src, root, "name", "<robot>")?.to_string(), at))
}

/// Reads the `<link>`s, `<joint>`s and `<material>`s among `root`'s children.
fn read_children(
    src: &mut Source,
    root: Node,
    robot: &mut RawRobot,
    materials: &mut std::collections::HashMap<String, Material>,
) -> Result<()> {
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "link" => match read_link(src, node) {
                Ok(l) => robot.push_link(l),
                Err(e) => {
                    src.report(e)?;
                    // Keep its name, so that joints naming it are no second problem.
                    if let Some(name) = node.attribute("name") {
                        let link = Link {
                            name: name.to_string(),
                            ..Link::default()
                        };
                        robot.push_link(RawLink {
                            link,
                            at: src.pos(node.range().start),
                        });
                    }
                }
            },
            "joint" => match read_joint(src, node)? {
                Some(j) => {
                    robot.joints.push(j.spec);
                    robot.joint_at.push(j.places);
                }
                None => src.left_out = true,
            },
            "material" => {
                let m = read_material(src, node, "<robot> <material>");
                if let Some(m) = keep(src, m.map(Some), None)? {
                    if let Some(name) = m.name.clone() {
                        materials.insert(name, m);
                    }
                }
            }
            // <gazebo>, <transmission> and anything else: for other tools.
            _ => {}
        }
    }
    Ok(())
}

/// Robot-level materials into the visuals that name them; a robot needs a link.
fn finish_robot(
    src: &Source,
    mut robot: RawRobot,
    materials: &std::collections::HashMap<String, Material>,
) -> Result<RawRobot> {
    // A visual's <material name="..."/> without a colour of its own takes the
    // robot-level material of that name (declared before or after the link).
    for link in &mut robot.links {
        for g in &mut link.visuals {
            if let Some(m) = g.material.as_mut() {
                if let Some(named) = m.name.as_ref().and_then(|n| materials.get(n)) {
                    m.rgba = m.rgba.or(named.rgba);
                    if m.texture.is_none() {
                        m.texture.clone_from(&named.texture);
                    }
                }
            }
        }
    }
    if robot.links.is_empty() {
        return Err(src.error(robot.at, "<robot> has no <link>"));
    }
    Ok(robot)
}

fn xml_error(src: &Source, e: &roxmltree::Error) -> Error {
    let pos = e.pos();
    let message = e.to_string().replace(&format!(" at {pos}"), "");
    if let roxmltree::Error::UnknownNamespace(prefix, _) = e {
        if prefix == "xacro" {
            return Error::Parse {
                location: text_pos(src, pos),
                message: xacro_message("a <xacro:...> element"),
            };
        }
    }
    let location = match e {
        roxmltree::Error::UnexpectedEndOfStream | roxmltree::Error::UnclosedRootNode => {
            src.location(src.text.len())
        }
        _ => text_pos(src, pos),
    };
    Error::Parse {
        location,
        message: one_line(&format!("not well-formed XML: {message}")),
    }
}

fn text_pos(src: &Source, pos: roxmltree::TextPos) -> Location {
    Location {
        file: src.file.map(str::to_string),
        line: pos.row as usize,
        column: pos.col as usize,
    }
}

fn xacro_message(what: &str) -> String {
    format!(
        "{what}: this is a xacro file, not plain URDF; expand it first \
         (`xacro robot.urdf.xacro > robot.urdf`) and load the result"
    )
}

/// A xacro file (an element in the xacro namespace or with the `xacro:`
/// prefix, or a `${...}` / `$(...)` substitution in an attribute) is refused.
/// Expanded files often still declare `xmlns:xacro`; that alone is fine.
fn reject_xacro(src: &Source, doc: &Document, skip_root: bool) -> Result<()> {
    let text = src.text;
    let root = doc.root_element();
    for node in doc
        .descendants()
        .filter(|n| n.is_element() && !(skip_root && *n == root))
    {
        let start = src.pos(node.range().start);
        let prefixed = text
            .get(start + 1..)
            .is_some_and(|s| s.starts_with("xacro:"));
        let in_ns = node
            .tag_name()
            .namespace()
            .is_some_and(|ns| ns.contains("wiki/xacro"));
        if prefixed || in_ns {
            return Err(src.error(
                start,
                xacro_message(&format!("<xacro:{}> element", node.tag_name().name())),
            ));
        }
        for a in node.attributes().filter(|_| !src.expanded) {
            let v = a.value();
            if v.contains("${") || v.contains("$(") {
                return Err(src.error(
                    src.pos(a.range_value().start),
                    xacro_message(&format!("{}=\"{v}\" has a xacro expression", a.name())),
                ));
            }
        }
    }
    Ok(())
}

/// The first child element called `name`.
fn child<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == name)
}

fn attr<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Attribute<'a, 'i>> {
    node.attributes().find(|a| a.name() == name)
}

fn required<'a>(src: &Source, node: Node<'a, '_>, name: &str, what: &str) -> Result<&'a str> {
    match attr(node, name) {
        Some(a) => Ok(a.value()),
        None => Err(src.error(
            src.pos(node.range().start),
            format!("{what} has no '{name}' attribute"),
        )),
    }
}

/// Byte offset of the token at `tok_offset` within the attribute's value; the
/// attribute's start where entities make the raw text differ from the value.
fn token_offset(src: &Source, node: Node, a: &Attribute, tok_offset: usize) -> usize {
    let r = a.range_value();
    match node.document().input_text().get(r.clone()) {
        Some(raw) if raw == a.value() => src.pos(r.start + tok_offset),
        _ => src.pos(a.range().start),
    }
}

/// The attribute `name` as exactly `N` numbers, or `None` if it is absent
/// (or, in check mode, malformed: the error is recorded).
fn numbers<const N: usize>(
    src: &Source,
    node: Node,
    name: &str,
    what: &str,
) -> Result<Option<[f64; N]>> {
    keep(src, exact_numbers(src, node, name, what), None)
}

fn exact_numbers<const N: usize>(
    src: &Source,
    node: Node,
    name: &str,
    what: &str,
) -> Result<Option<[f64; N]>> {
    let Some(a) = attr(node, name) else {
        return Ok(None);
    };
    let mut out = [0.0; N];
    let mut count = 0;
    for (off, tok) in tokens(a.value()) {
        let v = parse_number(tok).map_err(|m| {
            src.error(
                token_offset(src, node, &a, off),
                format!("{what}: {name}: {m}"),
            )
        })?;
        if count < N {
            out[count] = v;
        }
        count += 1;
    }
    if count != N {
        let needs = if N == 1 {
            "1 number".to_string()
        } else {
            format!("{N} numbers")
        };
        return Err(src.error(
            src.pos(a.range_value().start),
            format!("{what}: {name} needs {needs}, got {count}"),
        ));
    }
    Ok(Some(out))
}

fn number(src: &Source, node: Node, name: &str, what: &str) -> Result<Option<f64>> {
    Ok(numbers::<1>(src, node, name, what)?.map(|v| v[0]))
}

/// `<origin xyz rpy>` as the elementary sequence `Tx Ty Tz Rz Ry Rx` (zeros
/// left out) and its value `Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll)`.
fn origin(src: &Source, parent: Node, what: &str) -> Result<ConstTransform> {
    let Some(o) = child(parent, "origin") else {
        return Ok(ConstTransform::identity());
    };
    let what = format!("{what} <origin>");
    let xyz = numbers::<3>(src, o, "xyz", &what)?.unwrap_or([0.0; 3]);
    let rpy = numbers::<3>(src, o, "rpy", &what)?.unwrap_or([0.0; 3]);
    let [x, y, z] = xyz;
    let [roll, pitch, yaw] = rpy;
    let all = [
        Elementary::tx(x),
        Elementary::ty(y),
        Elementary::tz(z),
        Elementary::rz(yaw),
        Elementary::ry(pitch),
        Elementary::rx(roll),
    ];
    // Sized exactly: collecting a filter reserves room for 4 (416 bytes).
    let mut sequence = Vec::with_capacity(all.iter().filter(|e| !e.is_identity()).count());
    sequence.extend(all.into_iter().filter(|e| !e.is_identity()));
    Ok(ConstTransform {
        sequence,
        value: Pose::trans(x, y, z) * Pose::from_rpy(roll, pitch, yaw),
    })
}

fn read_link(src: &mut Source, node: Node) -> Result<RawLink> {
    let at = src.pos(node.range().start);
    let name = required(src, node, "name", "<link>")?.to_string();
    let what = format!("link '{name}'");
    let mut link = Link {
        name,
        ..Default::default()
    };
    if let Some(i) = child(node, "inertial") {
        link.inertial = Some(Box::new(read_inertial(src, i, &what)?));
    }
    for c in node.children().filter(Node::is_element) {
        let kind = c.tag_name().name();
        if kind == "visual" || kind == "collision" {
            let before = src.errors();
            let g = read_geometry(src, c, &format!("{what} <{kind}>"));
            let g = keep(src, g, None)?;
            // In check mode, one with an error of its own is left out.
            if let Some(g) = g.filter(|_| src.errors() == before) {
                if kind == "visual" {
                    link.visuals.push(g);
                } else {
                    link.collisions.push(g);
                }
            }
        }
    }
    Ok(RawLink { link, at })
}

fn read_inertial(src: &mut Source, node: Node, what: &str) -> Result<Inertial> {
    let origin = origin(src, node, &format!("{what} <inertial>"))?.value;
    let mass = match child(node, "mass") {
        Some(m) => number(src, m, "value", &format!("{what} <mass>"))?,
        None => None,
    };
    let mass_given = child(node, "mass").is_some_and(|m| attr(m, "value").is_some());
    let mass = mass.unwrap_or_else(|| {
        if mass_given {
            return 0.0; // malformed, already reported (check mode)
        }
        src.warn(
            src.pos(node.range().start),
            format!("{what}: <inertial> without a <mass value>; mass taken as 0"),
        );
        0.0
    });
    let mut inertia = [0.0; 6];
    match child(node, "inertia") {
        Some(t) => {
            let w = format!("{what} <inertia>");
            for (k, n) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]
                .iter()
                .enumerate()
            {
                match number(src, t, n, &w)? {
                    Some(v) => inertia[k] = v,
                    None if attr(t, n).is_some() => {} // malformed, already reported
                    None => src.warn(
                        src.pos(t.range().start),
                        format!("{w} has no '{n}'; taken as 0"),
                    ),
                }
            }
        }
        None => src.warn(
            src.pos(node.range().start),
            format!("{what}: <inertial> without <inertia>; inertia taken as 0"),
        ),
    }
    Ok(Inertial {
        origin,
        mass,
        inertia,
    })
}

/// A `<visual>` or `<collision>`; `None` (with a warning) when it has no
/// geometry this reader knows.
fn read_geometry(src: &mut Source, node: Node, what: &str) -> Result<Option<Geometry>> {
    let origin = origin(src, node, what)?.value;
    let name = attr(node, "name").map(|a| a.value().to_string());
    let Some(g) = child(node, "geometry") else {
        src.warn(
            src.pos(node.range().start),
            format!("{what} has no <geometry>; skipped"),
        );
        return Ok(None);
    };
    let Some(shape) = g.children().find(Node::is_element) else {
        src.warn(
            src.pos(g.range().start),
            format!("{what}: empty <geometry>; skipped"),
        );
        return Ok(None);
    };
    let kind = shape.tag_name().name();
    let w = format!("{what} <{kind}>");
    let need = |v: Option<f64>, attr_name: &str| {
        // A malformed value is reported already; the geometry is left out.
        if attr(shape, attr_name).is_some() {
            return Ok(v.unwrap_or(0.0));
        }
        v.ok_or_else(|| {
            src.error(
                src.pos(shape.range().start),
                format!("{w} has no '{attr_name}' attribute"),
            )
        })
    };
    let shape = match kind {
        "box" => Shape::Box {
            size: match numbers::<3>(src, shape, "size", &w)? {
                Some(size) => size,
                None if attr(shape, "size").is_some() => [0.0; 3], // reported
                None => {
                    return Err(src.error(
                        src.pos(shape.range().start),
                        format!("{w} has no 'size' attribute"),
                    ))
                }
            },
        },
        "cylinder" => Shape::Cylinder {
            radius: need(number(src, shape, "radius", &w)?, "radius")?,
            length: need(number(src, shape, "length", &w)?, "length")?,
        },
        "sphere" => Shape::Sphere {
            radius: need(number(src, shape, "radius", &w)?, "radius")?,
        },
        "mesh" => Shape::Mesh {
            filename: required(src, shape, "filename", &w)?.to_string(),
            scale: numbers::<3>(src, shape, "scale", &w)?.unwrap_or([1.0; 3]),
        },
        other => {
            src.warn(
                src.pos(shape.range().start),
                format!("{what}: unknown geometry <{other}>; skipped"),
            );
            return Ok(None);
        }
    };
    let material = match child(node, "material") {
        Some(m) if node.tag_name().name() == "visual" => {
            Some(read_material(src, m, &format!("{what} <material>"))?)
        }
        _ => None,
    };
    Ok(Some(Geometry {
        name,
        origin,
        shape,
        material,
    }))
}

/// A `<material>`: its name, `<color rgba>` and `<texture filename>`.
fn read_material(src: &mut Source, node: Node, what: &str) -> Result<Material> {
    let rgba = match child(node, "color") {
        Some(c) => numbers::<4>(src, c, "rgba", &format!("{what} <color>"))?,
        None => None,
    };
    let texture = child(node, "texture")
        .and_then(|t| attr(t, "filename"))
        .map(|a| a.value().to_string());
    Ok(Material {
        name: attr(node, "name").map(|a| a.value().to_string()),
        rgba,
        texture,
    })
}

fn joint_type(src: &Source, node: Node, name: &str) -> Result<JointType> {
    let Some(a) = attr(node, "type") else {
        return Err(src.error(
            src.pos(node.range().start),
            format!("<joint> '{name}' has no 'type' attribute"),
        ));
    };
    Ok(match a.value() {
        "revolute" => JointType::Revolute,
        "continuous" => JointType::Continuous,
        "prismatic" => JointType::Prismatic,
        "fixed" => JointType::Fixed,
        "floating" => JointType::Floating,
        "planar" => JointType::Planar,
        other => {
            return Err(src.error(
                src.pos(a.range_value().start),
                format!(
                    "joint '{name}': unknown joint type '{other}' (expected revolute, \
                     continuous, prismatic, fixed, floating or planar){}",
                    crate::frontend::xacro::suggest(
                        other,
                        [
                            "revolute",
                            "continuous",
                            "prismatic",
                            "fixed",
                            "floating",
                            "planar"
                        ]
                        .iter()
                    )
                    .map(|s| format!("; did you mean '{s}'?"))
                    .unwrap_or_default()
                ),
            ))
        }
    })
}

/// `<parent link>` or `<child link>`: the link name and where it is written.
fn end_link(src: &Source, node: Node, which: &str, what: &str) -> Result<(String, usize)> {
    let Some(e) = child(node, which) else {
        return Err(src.error(
            src.pos(node.range().start),
            format!("{what} has no <{which}> element"),
        ));
    };
    match attr(e, "link") {
        Some(a) => Ok((a.value().to_string(), src.pos(a.range_value().start))),
        None => Err(src.error(
            src.pos(e.range().start),
            format!("{what} <{which}> has no 'link' attribute"),
        )),
    }
}

/// A `<joint>`; `None` when it is left out (check mode: no name, no parent
/// or child link, every problem of it recorded). A joint whose type cannot
/// be read is kept as a fixed joint between its links, so that they are
/// checked too. The checks of the model (limits in order, a zero axis, links
/// and mimicked joints that exist) are the builder's.
fn read_joint(src: &mut Source, node: Node) -> Result<Option<RawJoint>> {
    let at = src.pos(node.range().start);
    let Some(name) = keep(src, required(src, node, "name", "<joint>").map(Some), None)? else {
        return Ok(None);
    };
    let name = name.to_string();
    let read_type = keep(src, joint_type(src, node, &name).map(Some), None)?;
    let joint_type = read_type.unwrap_or(JointType::Fixed);
    let what = format!("joint '{name}'");
    let parent = keep(src, end_link(src, node, "parent", &what).map(Some), None)?;
    let child_link = keep(src, end_link(src, node, "child", &what).map(Some), None)?;
    let origin = keep(src, origin(src, node, &what), ConstTransform::identity())?;
    let moving = !matches!(joint_type, JointType::Fixed | JointType::Floating);
    // URDF's default axis is x.
    let mut axis = [1.0, 0.0, 0.0];
    let mut axis_at = at;
    if let Some(a) = child(node, "axis") {
        axis_at = src.pos(a.range().start);
        if let Some(v) = numbers::<3>(src, a, "xyz", &format!("{what} <axis>"))? {
            if moving {
                // Huge components would overflow the norm; their direction is
                // what counts. A zero axis is the builder's to refuse.
                axis = if crate::pose::norm(v).is_finite() {
                    v
                } else {
                    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                    [v[0] / m, v[1] / m, v[2] / m]
                };
            }
        }
    }
    let mut extras = JointExtras::default();
    let mut limits = None;
    let mut limit_at = at;
    match child(node, "limit") {
        Some(l) => {
            limit_at = src.pos(l.range().start);
            let w = format!("{what} <limit>");
            let lower = number(src, l, "lower", &w)?;
            let upper = number(src, l, "upper", &w)?;
            extras.effort = number(src, l, "effort", &w)?;
            extras.velocity = number(src, l, "velocity", &w)?;
            if matches!(joint_type, JointType::Revolute | JointType::Prismatic) {
                // urdfdom's defaults: an absent bound is 0.
                let (lower, upper) = (lower.unwrap_or(0.0), upper.unwrap_or(0.0));
                // The widest numbers stand for no limits (fwdkin's export of an
                // unlimited prismatic joint, which URDF cannot express).
                let unlimited = lower == -f64::MAX && upper == f64::MAX;
                limits = (!unlimited).then_some(Limits { lower, upper });
            }
        }
        None => {
            // A mimic joint's limits bound no variable, so none is no loss.
            let free = child(node, "mimic").is_none();
            if free && matches!(joint_type, JointType::Revolute | JointType::Prismatic) {
                src.warn(
                    at,
                    format!(
                        "{what} is {} but has no <limit>; loaded without limits",
                        joint_type.name()
                    ),
                );
            }
        }
    }
    let mut mimic = None;
    let mut mimic_at = at;
    if let Some(m) = child(node, "mimic") {
        let w = format!("{what} <mimic>");
        let followed = keep(src, required(src, m, "joint", &w).map(Some), None)?;
        let multiplier = number(src, m, "multiplier", &w)?.unwrap_or(1.0);
        let offset = number(src, m, "offset", &w)?.unwrap_or(0.0);
        mimic_at = src.pos(m.range().start);
        if read_type == Some(JointType::Fixed) {
            src.warn(
                mimic_at,
                format!("{w}: a fixed joint does not move; ignored"),
            );
        } else if read_type.is_some() {
            mimic = followed.map(|f| (f.to_string(), multiplier, offset));
        }
    }
    if let Some(d) = child(node, "dynamics") {
        let w = format!("{what} <dynamics>");
        extras.damping = number(src, d, "damping", &w)?;
        extras.friction = number(src, d, "friction", &w)?;
    }
    if let Some(c) = child(node, "calibration") {
        let w = format!("{what} <calibration>");
        extras.calibration_rising = number(src, c, "rising", &w)?;
        extras.calibration_falling = number(src, c, "falling", &w)?;
    }
    if let Some(s) = child(node, "safety_controller") {
        let w = format!("{what} <safety_controller>");
        extras.soft_lower_limit = number(src, s, "soft_lower_limit", &w)?;
        extras.soft_upper_limit = number(src, s, "soft_upper_limit", &w)?;
        extras.k_position = number(src, s, "k_position", &w)?;
        extras.k_velocity = number(src, s, "k_velocity", &w)?;
    }
    let (Some((parent, parent_at)), Some((child_name, child_at))) = (parent, child_link) else {
        return Ok(None);
    };
    if read_type.is_none() {
        src.untyped_joints.insert(name.clone());
        limits = None;
    }
    let mut spec = JointSpec::of_type(name, joint_type)
        .between(parent, child_name)
        .origin(origin)
        .axis(axis);
    spec.limits = limits;
    spec.mimic = mimic;
    // Consecutive joints often have the same extras: one copy of them.
    spec.extras = SharedExtras::from(extras).shared_with(&src.last_extras);
    src.last_extras = spec.extras.clone();
    Ok(Some(RawJoint {
        spec,
        places: JointPlaces {
            at,
            parent: parent_at,
            child: child_at,
            mimic: mimic_at,
            axis: axis_at,
            limit: limit_at,
        },
    }))
}

/// What only `fwdkin check` reports (loading does not need it): `<limit>`
/// without `effort` or `velocity` (urdfdom refuses the file) and mesh files
/// that do not exist (resolved as `package://`, `file://` or relative paths).
fn check_only(src: &mut Source, root: Node) {
    let resolver = crate::package::PackageResolver::new(&[]);
    let base = src
        .file
        .and_then(|f| std::path::Path::new(f).parent().map(|p| p.to_path_buf()))
        .unwrap_or_else(|| std::path::PathBuf::from("."));
    for node in root.descendants().filter(Node::is_element) {
        match node.tag_name().name() {
            "limit"
                if node
                    .parent_element()
                    .is_some_and(|p| p.has_tag_name("joint")) =>
            {
                let missing: Vec<&str> = ["effort", "velocity"]
                    .into_iter()
                    .filter(|a| node.attribute(*a).is_none())
                    .collect();
                if !missing.is_empty() {
                    let joint = node
                        .parent_element()
                        .and_then(|p| p.attribute("name"))
                        .unwrap_or("?");
                    src.warn(
                        src.pos(node.range().start),
                        format!(
                            "joint '{joint}' <limit> has no {}: urdfdom and other URDF tools refuse it",
                            missing.join(" and ")
                        ),
                    );
                }
            }
            "mesh" => {
                let Some(file) = node.attribute("filename") else {
                    continue;
                };
                match resolver.resolve(file, &base) {
                    Ok(path) if path.is_file() => {}
                    Ok(path) => src.warn(
                        src.pos(node.range().start),
                        format!(
                            "mesh file '{file}' does not exist (looked at {})",
                            path.display()
                        ),
                    ),
                    Err(e) => src.warn(
                        src.pos(node.range().start),
                        format!("mesh file '{file}': {e}"),
                    ),
                }
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::error::{Error, Location};

    /// A chain of `n` fixed joints, about 120 bytes a link: several pieces.
    fn chain(n: usize) -> String {
        let mut s = String::from("<robot name=\"r\">\n<link name=\"l0\"/>\n");
        for i in 1..=n {
            s += &format!(
                "<link name=\"l{i}\"/>\n<joint name=\"j{i}\" type=\"fixed\">\
                 <parent link=\"l{}\"/><child link=\"l{i}\"/></joint>\n",
                i - 1
            );
        }
        s + "</robot>\n"
    }

    fn location_of(text: &str, offset: usize) -> (usize, usize) {
        let line = text[..offset].matches('\n').count() + 1;
        let column = offset - text[..offset].rfind('\n').map_or(0, |p| p + 1) + 1;
        (line, column)
    }

    #[test]
    fn problems_past_the_first_piece_are_at_their_line() {
        let text = chain(3000);
        assert!(text.len() > 4 * super::PIECE_BYTES, "{}", text.len());
        // A bad number, a warning and a missing link, each in a late piece.
        let bad = text.replace(
            "<joint name=\"j2900\" type=\"fixed\">",
            "<joint name=\"j2900\" type=\"fixed\"><origin xyz=\"0 0 x\"/>",
        );
        let e = crate::frontend::urdf::load_str(&bad, Some("c.urdf")).unwrap_err();
        let at = bad.find("x\"/>").unwrap();
        let (line, column) = location_of(&bad, at);
        assert_eq!(
            e.to_string(),
            format!("c.urdf:{line}:{column}: joint 'j2900' <origin>: xyz: 'x' is not a number")
        );
        let warned = text.replace(
            "<joint name=\"j2500\" type=\"fixed\">",
            "<joint name=\"j2500\" type=\"revolute\">",
        );
        let m = crate::frontend::urdf::load_str(&warned, None).unwrap();
        let (line, column) = location_of(&warned, warned.find("<joint name=\"j2500\"").unwrap());
        let w = &m.diagnostics()[0];
        assert_eq!(
            w.location,
            Some(Location {
                file: None,
                line,
                column
            })
        );
        assert_eq!(w.subject, "<joint name=\"j2500\">");
        let missing = text.replace("<parent link=\"l2700\"/>", "<parent link=\"l2700x\"/>");
        let Err(Error::Model { location, .. }) = crate::frontend::urdf::load_str(&missing, None)
        else {
            panic!("a missing link is a model error");
        };
        let (line, column) = location_of(&missing, missing.find("l2700x").unwrap());
        assert_eq!(location.map(|l| (l.line, l.column)), Some((line, column)));
        // The same chain loads whole: every link, in a chain.
        let m = crate::frontend::urdf::load_str(&text, None).unwrap();
        assert_eq!(m.links().len(), 3001);
        assert_eq!(m.links()[3000].name, "l3000");
    }

    #[test]
    fn xml_broken_in_a_late_piece_is_said_as_of_the_whole_document() {
        let text = chain(3000);
        let broken = text.replace("<link name=\"l2800\"/>", "<link name=\"l2800\">");
        let piecewise = crate::frontend::urdf::load_str(&broken, None).unwrap_err();
        let whole = roxmltree::Document::parse(&broken).unwrap_err();
        assert!(
            piecewise.to_string().contains("not well-formed XML"),
            "{piecewise}"
        );
        let pos = whole.pos();
        assert!(
            piecewise
                .to_string()
                .starts_with(&format!("{}:{}:", pos.row, pos.col)),
            "{piecewise} / {whole}"
        );
    }
}
