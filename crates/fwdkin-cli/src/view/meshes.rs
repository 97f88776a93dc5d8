//! The mesh files a model's visuals reference: resolved once at start
//! (`package://`, `file://`, relative paths, through the library's
//! [`PackageResolver`]), then served by id only. A mesh that cannot be found
//! or read becomes a warning and a placeholder, never a failure.

use fwdkin::model::Shape;
use fwdkin::package::PackageResolver;
use fwdkin::Model;
use std::path::{Component, Path, PathBuf};

/// The largest mesh or texture file served.
pub const MAX_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Mesh formats the page can draw, by file extension.
const MESH_FORMATS: [&str; 3] = ["stl", "obj", "dae"];
/// Files beside a mesh that its loader may ask for (DAE textures, OBJ `.mtl`).
const COMPANION_EXTENSIONS: [&str; 8] = ["png", "jpg", "jpeg", "gif", "bmp", "tga", "webp", "mtl"];

/// One referenced mesh file.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// The file name as the model writes it (`package://robot/meshes/a.dae`).
    pub url: String,
    /// Its format: `stl`, `obj`, `dae`, or the unsupported extension.
    pub format: String,
    /// The resolved, canonical file, when found, readable and drawable.
    pub path: Option<PathBuf>,
    /// Why it is drawn as a placeholder.
    pub warning: Option<String>,
}

/// Every distinct mesh file of `model`'s visuals, in first-use order.
/// `model_file`: the model's file (its folder is where relative paths and
/// the upward package search start); `None` for built-ins.
pub fn resolve_meshes(
    model: &Model,
    model_file: Option<&Path>,
    resolver: &PackageResolver,
) -> Vec<Mesh> {
    let base_dir = model_file
        .and_then(|f| f.parent())
        .map(|d| {
            if d.as_os_str().is_empty() {
                Path::new(".")
            } else {
                d
            }
        })
        .unwrap_or(Path::new("."));
    let mut meshes: Vec<Mesh> = Vec::new();
    for link in model.links() {
        for visual in &link.visuals {
            let Shape::Mesh { filename, .. } = &visual.shape else {
                continue;
            };
            if meshes.iter().any(|m| &m.url == filename) {
                continue;
            }
            // `package:///PKG/...` is resolved as `package://PKG/...` by the resolver.
            meshes.push(resolve_one(filename, base_dir, resolver));
        }
    }
    meshes
}

fn resolve_one(url: &str, base_dir: &Path, resolver: &PackageResolver) -> Mesh {
    let format = Path::new(url)
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let mut mesh = Mesh {
        url: url.to_string(),
        format: format.clone(),
        path: None,
        warning: None,
    };
    let found = resolver
        .resolve(url, base_dir)
        .map_err(|e| e.to_string())
        .and_then(|p| {
            std::fs::canonicalize(&p).map_err(|e| format!("cannot read {}: {e}", p.display()))
        })
        .and_then(|p| match std::fs::metadata(&p) {
            Ok(m) if m.is_file() && m.len() <= MAX_FILE_BYTES => Ok(p),
            Ok(m) if m.is_file() => Err(format!("{} is larger than 256 MiB", p.display())),
            Ok(_) => Err(format!("{} is not a file", p.display())),
            Err(e) => Err(format!("cannot read {}: {e}", p.display())),
        });
    match found {
        Ok(p) if MESH_FORMATS.contains(&format.as_str()) => mesh.path = Some(p),
        Ok(_) => {
            mesh.warning = Some(format!(
                "mesh {url}: format '.{format}' is not drawn (STL, OBJ and COLLADA .dae are); placeholder shown"
            ))
        }
        Err(e) => mesh.warning = Some(format!("mesh {url}: {e}; placeholder shown")),
    }
    mesh
}

/// The file behind `/mesh/ID/REST`: the mesh itself when `rest` is its file
/// name, or a texture or `.mtl` file inside the mesh's folder (no `..`, no
/// absolute path, no symlink leading out of the folder). `None`: 404.
pub fn file_for(mesh: &Mesh, rest: &str) -> Option<PathBuf> {
    let path = mesh.path.as_ref()?;
    if path
        .file_name()
        .is_some_and(|n| n.to_string_lossy() == rest)
    {
        return Some(path.clone());
    }
    let relative = Path::new(rest);
    let plain = !rest.is_empty()
        && !rest.contains('\\')
        && relative
            .components()
            .all(|c| matches!(c, Component::Normal(_)));
    let extension = relative
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if !plain || !COMPANION_EXTENSIONS.contains(&extension.as_str()) {
        return None;
    }
    let dir = path.parent()?;
    let candidate = std::fs::canonicalize(dir.join(relative)).ok()?;
    let meta = std::fs::metadata(&candidate).ok()?;
    (candidate.starts_with(dir) && meta.is_file() && meta.len() <= MAX_FILE_BYTES)
        .then_some(candidate)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("fwdkin-view-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("pkg/meshes")).unwrap();
        std::fs::canonicalize(dir).unwrap()
    }

    #[test]
    fn companion_files_stay_inside_the_mesh_folder() {
        let dir = scratch("companion");
        let meshes = dir.join("pkg/meshes");
        std::fs::write(meshes.join("a.dae"), "<COLLADA/>").unwrap();
        std::fs::write(meshes.join("tex.png"), "png").unwrap();
        std::fs::write(dir.join("secret.png"), "no").unwrap();
        std::fs::write(meshes.join("notes.txt"), "no").unwrap();
        let mesh = Mesh {
            url: "package://pkg/meshes/a.dae".into(),
            format: "dae".into(),
            path: Some(meshes.join("a.dae")),
            warning: None,
        };
        assert_eq!(file_for(&mesh, "a.dae"), Some(meshes.join("a.dae")));
        assert_eq!(file_for(&mesh, "tex.png"), Some(meshes.join("tex.png")));
        assert_eq!(file_for(&mesh, "../../secret.png"), None);
        assert_eq!(file_for(&mesh, "notes.txt"), None);
        assert_eq!(
            file_for(&mesh, &dir.join("secret.png").display().to_string()),
            None
        );
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(dir.join("secret.png"), meshes.join("link.png")).unwrap();
            assert_eq!(
                file_for(&mesh, "link.png"),
                None,
                "a symlink out of the folder"
            );
        }
    }

    #[test]
    fn missing_and_unsupported_meshes_are_warnings() {
        let dir = scratch("missing");
        std::fs::write(dir.join("pkg/meshes/b.3ds"), "x").unwrap();
        let resolver = PackageResolver::from_parts(std::slice::from_ref(&dir), None, None);
        let missing = resolve_one("package://pkg/meshes/none.stl", &dir, &resolver);
        assert!(missing.path.is_none());
        assert!(missing.warning.unwrap().contains("none.stl"));
        let unsupported = resolve_one("package://pkg/meshes/b.3ds", &dir, &resolver);
        assert!(unsupported.warning.unwrap().contains("'.3ds' is not drawn"));
        let nopkg = resolve_one("package://nopkg/x.stl", &dir, &resolver);
        assert!(nopkg.warning.unwrap().contains("package 'nopkg' not found"));
    }
}
