//! A small HTTP/1.1 server on the standard library: GET and HEAD only, one
//! thread per connection (at most [`MAX_CONNECTIONS`]), limits on request
//! size and time, `Connection: close`. Enough for a loopback viewer; no
//! async runtime, no extra crates.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// The longest request head (request line and headers) accepted.
pub const MAX_REQUEST_BYTES: usize = 16 * 1024;
/// How long a client may take to send its request.
pub const REQUEST_TIMEOUT: Duration = Duration::from_secs(10);
/// Connections served at the same time; more are answered 503.
pub const MAX_CONNECTIONS: usize = 32;

/// A parsed request: method, path and decoded query parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// `GET` or `HEAD`.
    pub method: String,
    /// The path, percent-decoded (`/api/pose`).
    pub path: String,
    /// The query parameters in order, percent-decoded.
    pub query: Vec<(String, String)>,
}

impl Request {
    /// The first value of query parameter `name`.
    pub fn param(&self, name: &str) -> Option<&str> {
        self.query
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }
}

/// A response: status, content type and body.
pub struct Response {
    /// HTTP status code.
    pub status: u16,
    /// `Content-Type`.
    pub content_type: &'static str,
    /// The body.
    pub body: Vec<u8>,
}

impl Response {
    /// 200 with a body.
    pub fn ok(content_type: &'static str, body: Vec<u8>) -> Response {
        Response {
            status: 200,
            content_type,
            body,
        }
    }
    /// A JSON body with status `status`.
    pub fn json(status: u16, value: &serde_json::Value) -> Response {
        Response {
            status,
            content_type: "application/json",
            body: value.to_string().into_bytes(),
        }
    }
    /// A plain-text error.
    pub fn error(status: u16, message: &str) -> Response {
        Response {
            status,
            content_type: "text/plain; charset=utf-8",
            body: format!("{message}\n").into_bytes(),
        }
    }
    /// 404 Not Found.
    pub fn not_found() -> Response {
        Response::error(404, "not found")
    }
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        400 => "Bad Request",
        404 => "Not Found",
        405 => "Method Not Allowed",
        408 => "Request Timeout",
        413 => "Payload Too Large",
        431 => "Request Header Fields Too Large",
        500 => "Internal Server Error",
        503 => "Service Unavailable",
        _ => "Error",
    }
}

/// Decodes `%XX` escapes (and `+` as space when `plus`); `None` for a bad
/// escape or bytes that are not UTF-8.
pub fn percent_decode(text: &str, plus: bool) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' => {
                let hex = text.get(i + 1..i + 3)?;
                out.push(u8::from_str_radix(hex, 16).ok()?);
                i += 3;
            }
            b'+' if plus => {
                out.push(b' ');
                i += 1;
            }
            b => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

/// Parses a request line's target into path and query.
fn parse_target(target: &str) -> Option<(String, Vec<(String, String)>)> {
    let (path, query) = target.split_once('?').unwrap_or((target, ""));
    let path = percent_decode(path, false)?;
    let mut params = Vec::new();
    for pair in query.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
        params.push((percent_decode(k, true)?, percent_decode(v, true)?));
    }
    Some((path, params))
}

/// Reads one request head; `Err` is the response to send instead.
fn read_request(stream: &TcpStream) -> Result<Request, Response> {
    let mut reader = BufReader::new(stream.take(MAX_REQUEST_BYTES as u64 + 1));
    let mut head = Vec::new();
    loop {
        let mut line = Vec::new();
        match reader.read_until(b'\n', &mut line) {
            Ok(0) => return Err(Response::error(400, "incomplete request")),
            Ok(_) => {}
            Err(_) => return Err(Response::error(408, "request timeout")),
        }
        if !line.ends_with(b"\n") {
            return Err(Response::error(431, "request head too large"));
        }
        if line == b"\r\n" || line == b"\n" {
            break;
        }
        head.push(String::from_utf8_lossy(&line).trim_end().to_string());
    }
    let first = head
        .first()
        .ok_or_else(|| Response::error(400, "empty request"))?;
    let mut parts = first.split(' ');
    let (method, target) = match (parts.next(), parts.next()) {
        (Some(m), Some(t)) => (m.to_string(), t),
        _ => return Err(Response::error(400, "bad request line")),
    };
    let has_body = head.iter().skip(1).any(|h| {
        let h = h.to_ascii_lowercase();
        (h.starts_with("content-length:") && h[15..].trim() != "0")
            || h.starts_with("transfer-encoding:")
    });
    if method != "GET" && method != "HEAD" {
        return Err(Response::error(405, "only GET and HEAD"));
    }
    if has_body {
        return Err(Response::error(413, "requests have no body here"));
    }
    let (path, query) =
        parse_target(target).ok_or_else(|| Response::error(400, "bad percent escape"))?;
    Ok(Request {
        method,
        path,
        query,
    })
}

fn write_response(mut stream: &TcpStream, response: &Response, head_only: bool) {
    let header = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-store\r\n\
         X-Content-Type-Options: nosniff\r\nContent-Security-Policy: default-src 'self'; \
         img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'\r\nConnection: close\r\n\r\n",
        response.status,
        reason(response.status),
        response.content_type,
        response.body.len()
    );
    let _ = stream.write_all(header.as_bytes());
    if !head_only {
        let _ = stream.write_all(&response.body);
    }
    let _ = stream.flush();
}

/// Serves `listener` forever, answering each request with `handler`.
pub fn serve<H>(listener: TcpListener, handler: H)
where
    H: Fn(&Request) -> Response + Send + Sync + 'static,
{
    let handler = Arc::new(handler);
    let active = Arc::new(AtomicUsize::new(0));
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        let _ = stream.set_nodelay(true);
        let _ = stream.set_read_timeout(Some(REQUEST_TIMEOUT));
        let _ = stream.set_write_timeout(Some(REQUEST_TIMEOUT));
        if active.load(Ordering::SeqCst) >= MAX_CONNECTIONS {
            write_response(
                &stream,
                &Response::error(503, "too many connections"),
                false,
            );
            continue;
        }
        active.fetch_add(1, Ordering::SeqCst);
        let (handler, active) = (Arc::clone(&handler), Arc::clone(&active));
        std::thread::spawn(move || {
            let response = match read_request(&stream) {
                Ok(request) => {
                    let r = handler(&request);
                    write_response(&stream, &r, request.method == "HEAD");
                    None
                }
                Err(r) => Some(r),
            };
            if let Some(r) = response {
                write_response(&stream, &r, false);
                // Read what the client still sends (briefly, boundedly), so
                // closing does not reset the connection before it reads the error.
                let _ = stream.shutdown(std::net::Shutdown::Write);
                let _ = stream.set_read_timeout(Some(Duration::from_millis(500)));
                let _ = std::io::copy(&mut (&stream).take(1 << 20), &mut std::io::sink());
            }
            active.fetch_sub(1, Ordering::SeqCst);
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_decoding_and_queries() {
        assert_eq!(percent_decode("a%20b+c", true).unwrap(), "a b c");
        assert_eq!(percent_decode("a+b", false).unwrap(), "a+b");
        assert_eq!(percent_decode("%2e%2E/", false).unwrap(), "../");
        assert!(percent_decode("%zz", false).is_none());
        assert!(percent_decode("%4", false).is_none());
        let (p, q) = parse_target("/api/pose?q=0.1%2C-2&frame=a+b").unwrap();
        assert_eq!(p, "/api/pose");
        assert_eq!(q[0], ("q".into(), "0.1,-2".into()));
        assert_eq!(q[1], ("frame".into(), "a b".into()));
    }
}
