//! The URDF front end never panics: thousands of mutated and truncated
//! variants of the real robots (deterministic, seeded in-test generator).
//! Whatever loads must also give finite poses at q = 0, and export and load again.

mod support;

use fwdkin::frontend::urdf;

use support::Rng;

/// Fragments that hit the parser's and the checker's corners: the XML and
/// URDF dictionaries of the mutation fuzzer (crates/fwdkin-fuzz), one file each.
const XML_TOKENS: &[&str] = include!("data/fuzz/xml_tokens.rs");
const URDF_TOKENS: &[&str] = include!("data/fuzz/urdf_tokens.rs");

/// Token `i` of the two dictionaries, one after the other.
fn token(i: usize) -> &'static str {
    XML_TOKENS
        .get(i)
        .copied()
        .unwrap_or_else(|| URDF_TOKENS[i - XML_TOKENS.len()])
}

fn mutate(rng: &mut Rng, src: &[u8]) -> Vec<u8> {
    let mut v = src.to_vec();
    for _ in 0..1 + rng.below(4) {
        let n = v.len();
        match rng.below(7) {
            0 => v.truncate(rng.below(n + 1)),
            1 => {
                let a = rng.below(n + 1);
                let b = (a + rng.below(64)).min(n);
                v.drain(a..b);
            }
            2 => {
                let at = rng.below(n + 1);
                let t = token(rng.below(XML_TOKENS.len() + URDF_TOKENS.len())).as_bytes();
                v.splice(at..at, t.iter().copied());
            }
            3 => {
                if n > 0 {
                    let at = rng.below(n);
                    v[at] = rng.next_u64() as u8;
                }
            }
            4 => {
                // Duplicate a slice (duplicate names, repeated elements).
                let a = rng.below(n + 1);
                let b = (a + rng.below(400)).min(n);
                let piece = v[a..b].to_vec();
                let at = rng.below(n + 1);
                v.splice(at..at, piece);
            }
            5 => {
                // Swap a digit for another character.
                // (An empty text has no position to pick.)
                if let Some(p) = (0..16)
                    .filter(|_| n > 0)
                    .map(|_| rng.below(n))
                    .find(|&p| v[p].is_ascii_digit())
                {
                    v[p] = b"0123456789.-+eE x"[rng.below(17)];
                }
            }
            _ => {
                // Replace an attribute value's quote, unbalancing the markup.
                if let Some(p) = (0..16)
                    .filter(|_| n > 0)
                    .map(|_| rng.below(n))
                    .find(|&p| v[p] == b'"')
                {
                    v[p] = b'\'';
                }
            }
        }
    }
    v
}

#[test]
fn thousands_of_mutated_robots_never_panic() {
    let files = support::urdf_files(&[
        "urdf/joint_types.urdf",
        "urdf/mimic_chain.urdf",
        "urdf/tolerated.urdf",
    ]);
    let mut rng = Rng::new(0x9e37_79b9_7f4a_7c15);
    let (mut loaded, mut rejected) = (0, 0);
    for file in &files {
        let src = std::fs::read(support::data(file)).unwrap();
        for i in 0..400 {
            let bytes = mutate(&mut rng, &src);
            let text = String::from_utf8_lossy(&bytes);
            let result = std::panic::catch_unwind(|| {
                urdf::load_str(&text, Some(file)).map(|m| {
                    let mut data = m.data();
                    m.forward_kinematics(&vec![0.0; m.dof()], &mut data)
                        .unwrap();
                    assert!(data.o_m_frame.iter().all(|p| p.is_finite()));
                    // What loads can be written and loads again.
                    let text = fwdkin::export::urdf::to_urdf(&m).unwrap().text;
                    let back = urdf::load_str(&text, None).unwrap();
                    assert_eq!(back.variable_names(), m.variable_names());
                })
            });
            match result {
                Ok(Ok(())) => loaded += 1,
                Ok(Err(e)) => {
                    let e = e.to_string();
                    assert!(!e.contains('\n') && !e.is_empty(), "{file} #{i}: {e:?}");
                    rejected += 1;
                }
                Err(_) => panic!("{file} variant #{i} panicked; its text:\n{text}"),
            }
        }
    }
    // Both outcomes occur, so the mutations reach past the XML parser.
    assert!(
        loaded > 200 && rejected > 1000,
        "{loaded} loaded, {rejected} rejected"
    );
}

#[test]
fn every_truncation_of_a_real_robot_is_handled() {
    let text = std::fs::read_to_string(support::data("robots/iiwa14.urdf")).unwrap();
    for end in (0..text.len())
        .filter(|&e| text.is_char_boundary(e))
        .step_by(3)
    {
        let _ = urdf::load_str(&text[..end], None);
    }
}
