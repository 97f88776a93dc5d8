//! The server behind `fwdkin view`: the page's own assets (compiled into the
//! binary), the JSON API ([`api`]) and the mesh files the model references
//! ([`meshes`]), over a small std-only HTTP server ([`http`]). Anything
//! else is 404.

pub mod api;
pub mod http;
pub mod meshes;

use http::{Request, Response};
use meshes::Mesh;
use std::net::TcpListener;

/// The page's files, compiled in: (path, content type, bytes).
const ASSETS: [(&str, &str, &[u8]); 5] = [
    (
        "/",
        "text/html; charset=utf-8",
        include_bytes!("../../assets/viewer/index.html"),
    ),
    (
        "/viewer.js",
        "text/javascript; charset=utf-8",
        include_bytes!("../../assets/viewer/viewer.js"),
    ),
    (
        "/viewer.css",
        "text/css; charset=utf-8",
        include_bytes!("../../assets/viewer/viewer.css"),
    ),
    (
        "/three.bundle.js",
        "text/javascript; charset=utf-8",
        include_bytes!("../../assets/viewer/three.bundle.js"),
    ),
    (
        "/three.LICENSE",
        "text/plain; charset=utf-8",
        include_bytes!("../../assets/viewer/three.LICENSE"),
    ),
];

/// What the server serves: the model, its resolved meshes and the
/// precomputed `/api/model` body.
pub struct Viewer {
    /// The model.
    pub model: fwdkin::Model,
    /// Its mesh files.
    pub meshes: Vec<Mesh>,
    model_body: Vec<u8>,
}

impl Viewer {
    /// A viewer of `model`; `title` is what the page's title shows.
    pub fn new(model: fwdkin::Model, meshes: Vec<Mesh>, title: &str) -> Viewer {
        let model_body = api::model_json(&model, &meshes, title)
            .to_string()
            .into_bytes();
        Viewer {
            model,
            meshes,
            model_body,
        }
    }

    /// Answers one request.
    pub fn handle(&self, request: &Request) -> Response {
        let path = request.path.as_str();
        let path = if path == "/index.html" { "/" } else { path };
        if let Some((_, kind, bytes)) = ASSETS.iter().find(|(p, _, _)| *p == path) {
            return Response::ok(kind, bytes.to_vec());
        }
        let json = |(status, value): (u16, serde_json::Value)| Response::json(status, &value);
        match path {
            "/api/model" => Response::ok("application/json", self.model_body.clone()),
            "/api/pose" => json(api::pose(
                &self.model,
                request.param("q"),
                request.param("frame"),
                request.param("relative_to"),
            )),
            "/api/workspace" => json(api::workspace_points(
                &self.model,
                request.param("frame"),
                request.param("samples"),
            )),
            _ => match path.strip_prefix("/mesh/") {
                Some(rest) => self.mesh_file(rest),
                None => Response::not_found(),
            },
        }
    }

    /// `/mesh/ID/NAME`: a referenced mesh, or a file beside it that its loader needs.
    fn mesh_file(&self, rest: &str) -> Response {
        let Some((id, name)) = rest.split_once('/') else {
            return Response::not_found();
        };
        let Some(mesh) = id.parse::<usize>().ok().and_then(|i| self.meshes.get(i)) else {
            return Response::not_found();
        };
        let Some(file) = meshes::file_for(mesh, name) else {
            return Response::not_found();
        };
        match std::fs::read(&file) {
            Ok(bytes) => Response::ok(content_type(&file), bytes),
            Err(_) => Response::not_found(),
        }
    }
}

fn content_type(path: &std::path::Path) -> &'static str {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "png" => "image/png",
        "jpg" | "jpeg" => "image/jpeg",
        "gif" => "image/gif",
        "webp" => "image/webp",
        "dae" => "model/vnd.collada+xml",
        "obj" | "mtl" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// Serves `viewer` on `listener` until the process ends.
pub fn serve(listener: TcpListener, viewer: Viewer) {
    http::serve(listener, move |r| viewer.handle(r));
}
