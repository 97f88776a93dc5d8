//! `fwdkin view`: the robot in the browser — meshes, joint sliders, frames,
//! live poses. A local web server (see `src/view/`) serves one page; the
//! library computes every pose, the page only draws.

#[path = "../view/mod.rs"]
mod server;

use crate::common::{self, CmdResult};
use std::net::TcpListener;
use std::path::{Path, PathBuf};

/// Arguments of `fwdkin view`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a URDF, xacro, MJCF or .toml file, or builtin:NAME.
    pub model: String,
    /// Initial joint values (rad and m; `--deg`: angles in degrees):
    /// comma-separated in the model's joint order, or a JSON object from joint name to value.
    #[arg(long, allow_hyphen_values = true, value_name = "VALUES")]
    pub q: Option<String>,
    /// Read --q in degrees and show angles in degrees.
    #[arg(long)]
    pub deg: bool,
    /// TCP port (0: any free port).
    #[arg(long, default_value_t = 8765)]
    pub port: u16,
    /// Address to listen on. Anything but loopback lets other machines see the model.
    #[arg(long, default_value = "127.0.0.1", value_name = "ADDR")]
    pub host: String,
    /// Don't open a browser.
    #[arg(long)]
    pub no_open: bool,
}

/// Runs `fwdkin view`: prints the URL, opens a browser, serves until Ctrl-C.
pub fn run(args: Args) -> CmdResult {
    let model = common::load_model(&args.model)?;
    model.require_numeric().map_err(|e| e.to_string())?;
    let q_user = match &args.q {
        Some(text) => common::parse_q(&model, text).map_err(|e| format!("--q: {e}"))?,
        None => model.neutral_q(),
    };
    let q = common::to_si(&model, &q_user, args.deg);
    model.check_q(&q).map_err(|e| format!("--q: {e}"))?;

    let model_file = (!args.model.starts_with("builtin:")).then(|| PathBuf::from(&args.model));
    let resolver = fwdkin::package::PackageResolver::new(&common::load_options().package_paths);
    let meshes = server::meshes::resolve_meshes(&model, model_file.as_deref(), &resolver);
    let title = match &model_file {
        Some(f) => format!(
            "{} ({})",
            model.name(),
            f.file_name()
                .map(|n| n.to_string_lossy())
                .unwrap_or_default()
        ),
        None => model.name().to_string(),
    };

    let listener = TcpListener::bind((args.host.as_str(), args.port)).map_err(|e| {
        let hint = if e.kind() == std::io::ErrorKind::AddrInUse {
            " (--port 0 picks a free port)"
        } else {
            ""
        };
        format!("cannot listen on {}:{}: {e}{hint}", args.host, args.port)
    })?;
    let address = listener.local_addr().map_err(|e| e.to_string())?;
    let host = if address.ip().is_unspecified() {
        "127.0.0.1".to_string()
    } else if address.is_ipv6() {
        format!("[{}]", address.ip())
    } else {
        address.ip().to_string()
    };
    let mut url = format!("http://{host}:{}/", address.port());
    let mut params = Vec::new();
    if q.iter().any(|v| *v != 0.0) {
        let values: Vec<String> = q.iter().map(|v| v.to_string()).collect();
        params.push(format!("q={}", values.join(",")));
    }
    if args.deg {
        params.push("deg=1".to_string());
    }
    if !params.is_empty() {
        url = format!("{url}?{}", params.join("&"));
    }
    // The URL first, on its own line: scripts and tests read it.
    common::out_str(&format!("{url}\n"))?;
    common::finish_stdout()?;
    if !address.ip().is_loopback() {
        common::warn(&format!(
            "listening on {address}: other machines can see this model and its mesh files"
        ));
    }
    for m in &meshes {
        if let Some(w) = &m.warning {
            common::warn(w);
        }
    }
    eprintln!(
        "fwdkin: serving {} (Ctrl-C stops)",
        fwdkin::escape::terminal_text(model.name())
    );
    if !args.no_open {
        open_browser(&url);
    }
    server::serve(listener, server::Viewer::new(model, meshes, &title));
    Ok(())
}

/// Opens `url` in the desktop's browser, if there is one; silent otherwise.
fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else {
        "xdg-open"
    };
    let desktop = cfg!(target_os = "macos")
        || std::env::var_os("DISPLAY").is_some()
        || std::env::var_os("WAYLAND_DISPLAY").is_some();
    let found = std::env::var_os("PATH")
        .is_some_and(|p| std::env::split_paths(&p).any(|d| Path::new(&d).join(opener).is_file()));
    if desktop && found {
        let _ = std::process::Command::new(opener)
            .arg(url)
            .stdin(std::process::Stdio::null())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn();
    }
}
