//! ROS packages: where `package://PKG/path` and xacro's `$(find PKG)` point.
//!
//! One resolver serves xacro, URDF meshes and the viewer. A package `PKG` is
//! looked for, in this order:
//! 1. in each `--package-path` folder (the folder itself, or a folder below
//!    it, up to [`SEARCH_DEPTH`] levels, that is named `PKG` or whose
//!    `package.xml` names `PKG`);
//! 2. likewise in each entry of `ROS_PACKAGE_PATH` (ROS 1);
//! 3. as `PREFIX/share/PKG` for each entry of `AMENT_PREFIX_PATH` (ROS 2);
//! 4. up from the file that refers to it: each ancestor folder that is the
//!    package (its `package.xml` names `PKG`, or it is named `PKG`), or that
//!    holds a folder named `PKG` (a sibling package in the same workspace).
//!
//! ```
//! use fwdkin::package::PackageResolver;
//! let dir = std::env::temp_dir().join("fwdkin-doc-package");
//! std::fs::create_dir_all(dir.join("my_robot/meshes")).unwrap();
//! let resolver = PackageResolver::from_parts(std::slice::from_ref(&dir), None, None);
//! let mesh = resolver.resolve("package://my_robot/meshes/base.stl", &dir).unwrap();
//! assert_eq!(mesh, dir.join("my_robot/meshes/base.stl"));
//! ```

use std::fmt;
use std::path::{Path, PathBuf};

/// How many folder levels below a search root a package is looked for.
pub const SEARCH_DEPTH: usize = 4;

/// Finds ROS packages by name; see the [module documentation](self) for the order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PackageResolver {
    package_paths: Vec<PathBuf>,
    ros_package_path: Vec<PathBuf>,
    ament_prefix_path: Vec<PathBuf>,
}

/// A package that none of the searched places holds.
#[derive(Clone, Debug, PartialEq)]
pub struct PackageNotFound {
    /// The package asked for.
    pub package: String,
    /// Every place that was searched, in order.
    pub searched: Vec<PathBuf>,
}

impl fmt::Display for PackageNotFound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "package '{}' not found (searched: ", self.package)?;
        if self.searched.is_empty() {
            write!(
                f,
                "nowhere: give a package path, LoadOptions::package_paths"
            )?;
        }
        for (i, p) in self.searched.iter().take(12).enumerate() {
            if i > 0 {
                write!(f, ", ")?;
            }
            write!(f, "{}", p.display())?;
        }
        if self.searched.len() > 12 {
            write!(f, ", ... ({} places)", self.searched.len())?;
        }
        write!(f, ")")
    }
}

impl std::error::Error for PackageNotFound {}

fn split_path_list(list: Option<&str>) -> Vec<PathBuf> {
    list.map(|s| {
        std::env::split_paths(s)
            .filter(|p| !p.as_os_str().is_empty())
            .collect()
    })
    .unwrap_or_default()
}

impl PackageResolver {
    /// A resolver with the given `--package-path` folders and the
    /// environment's `ROS_PACKAGE_PATH` and `AMENT_PREFIX_PATH`.
    pub fn new(package_paths: &[PathBuf]) -> Self {
        let ros = std::env::var("ROS_PACKAGE_PATH").ok();
        let ament = std::env::var("AMENT_PREFIX_PATH").ok();
        Self::from_parts(package_paths, ros.as_deref(), ament.as_deref())
    }

    /// A resolver from explicit parts (no environment read): `--package-path`
    /// folders and the values `ROS_PACKAGE_PATH` and `AMENT_PREFIX_PATH` would have.
    pub fn from_parts(
        package_paths: &[PathBuf],
        ros_package_path: Option<&str>,
        ament_prefix_path: Option<&str>,
    ) -> Self {
        PackageResolver {
            package_paths: package_paths.to_vec(),
            ros_package_path: split_path_list(ros_package_path),
            ament_prefix_path: split_path_list(ament_prefix_path),
        }
    }

    /// The root folder of package `package`; `near` is the file (or folder)
    /// that refers to it, whose ancestors are searched last.
    pub fn find(&self, package: &str, near: Option<&Path>) -> Result<PathBuf, PackageNotFound> {
        // Exact first (a `package.xml` naming the package wins); then, as ROS
        // users expect of installed trees such as example-robot-data (folder
        // `example-robot-data`, package.xml `example_robot_descriptions`), a
        // folder of the package's name whatever its package.xml says.
        self.find_matching(package, near, Match::Exact)
            .or_else(|_| self.find_matching(package, near, Match::FolderName))
    }

    fn find_matching(
        &self,
        package: &str,
        near: Option<&Path>,
        how: Match,
    ) -> Result<PathBuf, PackageNotFound> {
        let mut searched = Vec::new();
        let valid = !package.is_empty()
            && !package.contains(['/', '\\'])
            && package != "."
            && package != "..";
        if valid {
            for root in self.package_paths.iter().chain(&self.ros_package_path) {
                searched.push(root.clone());
                if let Some(found) = search_below(root, package, SEARCH_DEPTH, how) {
                    return Ok(found);
                }
            }
            for prefix in &self.ament_prefix_path {
                let share = prefix.join("share").join(package);
                if share.is_dir() {
                    return Ok(share);
                }
                searched.push(share);
            }
            if let Some(near) = near {
                let start = if near.is_dir() {
                    Some(near)
                } else {
                    near.parent()
                };
                for dir in start.into_iter().flat_map(Path::ancestors) {
                    let dir = if dir.as_os_str().is_empty() {
                        Path::new(".")
                    } else {
                        dir
                    };
                    searched.push(dir.to_path_buf());
                    if is_package(dir, package, how) {
                        return Ok(dir.to_path_buf());
                    }
                    let sibling = dir.join(package);
                    if sibling.is_dir() {
                        return Ok(sibling);
                    }
                }
            }
        }
        Err(PackageNotFound {
            package: package.to_string(),
            searched,
        })
    }

    /// The file a URDF or xacro reference points at: `package://PKG/path`
    /// through [`find`](Self::find), `file:///abs/path` as is, and any other
    /// path relative to `base_dir` (the referring file's folder).
    pub fn resolve(&self, url: &str, base_dir: &Path) -> Result<PathBuf, PackageNotFound> {
        // `package:///PKG/...` (an empty authority, as some installed URDFs
        // write it) means `package://PKG/...`.
        let url = match url.strip_prefix("package:///") {
            Some(rest) => format!("package://{rest}"),
            None => url.to_string(),
        };
        let url = url.as_str();
        if let Some(rest) = url.strip_prefix("package://") {
            let (package, path) = rest.split_once('/').unwrap_or((rest, ""));
            let root = self.find(package, Some(base_dir))?;
            return Ok(if path.is_empty() {
                root
            } else {
                root.join(path)
            });
        }
        if let Some(abs) = url.strip_prefix("file://") {
            return Ok(PathBuf::from(abs));
        }
        let path = Path::new(url);
        Ok(if path.is_absolute() {
            path.to_path_buf()
        } else {
            base_dir.join(path)
        })
    }
}

/// How a folder is matched to a package name.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Match {
    /// Its `package.xml` names the package, or it has none and its folder name is the package's.
    Exact,
    /// Its folder name is the package's, whatever its `package.xml` says.
    FolderName,
}

/// Whether `dir` is package `package` (see [`Match`]).
fn is_package(dir: &Path, package: &str, how: Match) -> bool {
    let named = dir.file_name().is_some_and(|n| n == package) && dir.is_dir();
    match (how, package_xml_name(&dir.join("package.xml"))) {
        (Match::Exact, Some(name)) => name == package,
        _ => named,
    }
}

/// Breadth-first search below `root` for package `package`, `depth` levels deep.
fn search_below(root: &Path, package: &str, depth: usize, how: Match) -> Option<PathBuf> {
    let mut level = vec![root.to_path_buf()];
    for _ in 0..=depth {
        let mut next = Vec::new();
        for dir in &level {
            if is_package(dir, package, how) {
                return Some(dir.clone());
            }
            let Ok(entries) = std::fs::read_dir(dir) else {
                continue;
            };
            let mut children: Vec<PathBuf> = entries
                .filter_map(|e| e.ok())
                .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
                .map(|e| e.path())
                .filter(|p| {
                    !p.file_name()
                        .is_some_and(|n| n.to_string_lossy().starts_with('.'))
                })
                .collect();
            children.sort();
            next.extend(children);
        }
        level = next;
        if level.is_empty() {
            break;
        }
    }
    None
}

/// The `<name>` a `package.xml` declares, if the file exists and has one.
fn package_xml_name(path: &Path) -> Option<String> {
    const MAX: u64 = 1 << 20;
    let meta = std::fs::metadata(path).ok()?;
    if !meta.is_file() || meta.len() > MAX {
        return None;
    }
    let text = std::fs::read_to_string(path).ok()?;
    let start = text.find("<name>")? + "<name>".len();
    let end = text[start..].find("</name>")? + start;
    Some(text[start..end].trim().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("fwdkin-package-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn package_xml_name_wins_over_folder_name() {
        let dir = scratch("xml");
        std::fs::create_dir_all(dir.join("src/arm_description_pkg")).unwrap();
        std::fs::write(
            dir.join("src/arm_description_pkg/package.xml"),
            "<package format=\"3\">\n  <name>arm_description</name>\n</package>\n",
        )
        .unwrap();
        let r = PackageResolver::from_parts(std::slice::from_ref(&dir), None, None);
        assert_eq!(
            r.find("arm_description", None).unwrap(),
            dir.join("src/arm_description_pkg")
        );
        // The folder's own name counts only when no package.xml names the package.
        assert_eq!(
            r.find("arm_description_pkg", None).unwrap(),
            dir.join("src/arm_description_pkg")
        );
    }

    #[test]
    fn an_exact_package_xml_beats_a_folder_of_the_same_name() {
        let dir = scratch("exact");
        std::fs::create_dir_all(dir.join("a/robot")).unwrap();
        std::fs::write(
            dir.join("a/robot/package.xml"),
            "<package><name>other</name></package>",
        )
        .unwrap();
        std::fs::create_dir_all(dir.join("b/real")).unwrap();
        std::fs::write(
            dir.join("b/real/package.xml"),
            "<package><name>robot</name></package>",
        )
        .unwrap();
        let r = PackageResolver::from_parts(std::slice::from_ref(&dir), None, None);
        assert_eq!(r.find("robot", None).unwrap(), dir.join("b/real"));
    }

    #[test]
    fn triple_slash_package_urls_name_the_package() {
        let dir = scratch("triple");
        std::fs::create_dir_all(dir.join("talos_data/meshes")).unwrap();
        let r = PackageResolver::from_parts(std::slice::from_ref(&dir), None, None);
        assert_eq!(
            r.resolve("package:///talos_data/meshes/a.stl", &dir)
                .unwrap(),
            dir.join("talos_data/meshes/a.stl")
        );
    }

    #[test]
    fn ament_share_and_ros_package_path() {
        let dir = scratch("env");
        std::fs::create_dir_all(dir.join("install/share/gripper")).unwrap();
        std::fs::create_dir_all(dir.join("ros1/stack/base")).unwrap();
        let ament = dir.join("install").display().to_string();
        let ros = dir.join("ros1").display().to_string();
        let r = PackageResolver::from_parts(&[], Some(&ros), Some(&ament));
        assert_eq!(
            r.find("gripper", None).unwrap(),
            dir.join("install/share/gripper")
        );
        assert_eq!(r.find("base", None).unwrap(), dir.join("ros1/stack/base"));
    }

    #[test]
    fn up_from_the_referring_file_finds_the_package_and_its_siblings() {
        let dir = scratch("up");
        std::fs::create_dir_all(dir.join("ws/robot_description/urdf")).unwrap();
        std::fs::create_dir_all(dir.join("ws/robot_meshes/meshes")).unwrap();
        let urdf = dir.join("ws/robot_description/urdf/robot.urdf");
        std::fs::write(&urdf, "<robot name=\"r\"/>").unwrap();
        let r = PackageResolver::from_parts(&[], None, None);
        assert_eq!(
            r.find("robot_description", Some(&urdf)).unwrap(),
            dir.join("ws/robot_description")
        );
        let mesh = r
            .resolve(
                "package://robot_meshes/meshes/a.stl",
                urdf.parent().unwrap(),
            )
            .unwrap();
        assert_eq!(mesh, dir.join("ws/robot_meshes/meshes/a.stl"));
    }

    #[test]
    fn a_missing_package_names_where_it_looked() {
        let dir = scratch("missing");
        let r = PackageResolver::from_parts(
            std::slice::from_ref(&dir),
            None,
            Some("/nonexistent/prefix"),
        );
        let e = r.find("nowhere_pkg", None).unwrap_err();
        let text = e.to_string();
        assert!(
            text.starts_with("package 'nowhere_pkg' not found (searched: "),
            "{text}"
        );
        assert!(text.contains(&dir.display().to_string()), "{text}");
        assert!(
            text.contains("/nonexistent/prefix/share/nowhere_pkg"),
            "{text}"
        );
    }

    #[test]
    fn package_names_with_separators_are_refused() {
        let dir = scratch("sep");
        let r = PackageResolver::from_parts(&[dir], None, None);
        assert!(r.find("../etc", None).is_err());
        assert!(r.find("", None).is_err());
    }

    #[test]
    fn relative_and_file_urls() {
        let r = PackageResolver::from_parts(&[], None, None);
        let base = Path::new("/robots/arm");
        assert_eq!(
            r.resolve("meshes/a.dae", base).unwrap(),
            base.join("meshes/a.dae")
        );
        assert_eq!(
            r.resolve("file:///m/a.stl", base).unwrap(),
            PathBuf::from("/m/a.stl")
        );
        assert_eq!(
            r.resolve("/abs/a.stl", base).unwrap(),
            PathBuf::from("/abs/a.stl")
        );
    }
}
