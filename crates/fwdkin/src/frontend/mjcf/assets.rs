//! `<asset>`: mesh files (resolved against `meshdir`, for the viewer) and material colours.

use super::compiler::Compiler;
use super::numbers::fixed;
use super::source::{El, Files};
use crate::error::Result;
use crate::pose::Vec3;
use std::collections::HashMap;
use std::path::Path;

/// Mesh name → (file, scale) and material name → rgba.
pub(super) type Assets = (HashMap<String, (String, Vec3)>, HashMap<String, [f64; 4]>);

/// Reads every `<asset>` of the root. A mesh without a name is named after
/// its file's stem, as in MuJoCo.
pub(super) fn read(files: &Files, root: &El, c: &Compiler) -> Result<Assets> {
    let mut meshes = HashMap::new();
    let mut materials = HashMap::new();
    let dir = files.main_dir().join(c.meshdir.as_deref().unwrap_or(""));
    for asset in root.children_named("asset") {
        for m in asset.children_named("mesh") {
            let Some(file) = m.attr("file") else { continue };
            let name = match m.attr("name") {
                Some(n) => n.value.clone(),
                None => Path::new(&file.value)
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default(),
            };
            // In check mode a bad scale is reported and 1 stands in.
            let scale = match m.attr("scale").map(|a| fixed::<3>(files, a, "<mesh>")) {
                Some(Ok(s)) => s,
                Some(Err(e)) => {
                    files.report(e)?;
                    [1.0; 3]
                }
                None => [1.0; 3],
            };
            let path = if Path::new(&file.value).is_absolute() {
                file.value.clone()
            } else {
                dir.join(&file.value).to_string_lossy().into_owned()
            };
            meshes.insert(name, (path, scale));
        }
        for m in asset.children_named("material") {
            if let (Some(n), Some(rgba)) = (m.attr("name"), m.attr("rgba")) {
                // In check mode a material with a bad colour is reported and skipped.
                match fixed::<4>(files, rgba, "<material>") {
                    Ok(c) => {
                        materials.insert(n.value.clone(), c);
                    }
                    Err(e) => files.report(e)?,
                }
            }
        }
    }
    Ok((meshes, materials))
}
