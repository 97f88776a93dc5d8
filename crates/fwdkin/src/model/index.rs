//! Finding frames and variables by name without a second copy of every
//! name: a hash table of positions (4 bytes a slot, at most half full),
//! whose names are read where they are kept (the frames, the variables).
//! A `HashMap<String, usize>` took about 100 bytes a name (the key's copy and
//! its buckets), 200 bytes a link of a URDF chain.

use std::hash::{BuildHasher, RandomState};

/// Positions by name; the names live elsewhere, read through `name_of`.
#[derive(Clone, Debug, Default)]
pub(crate) struct NameIndex {
    /// `EMPTY` or a position; a power of two long (or empty).
    slots: Vec<u32>,
    len: usize,
    /// Random keys, as `HashMap`'s: a file cannot choose names that collide.
    hasher: RandomState,
}

const EMPTY: u32 = u32::MAX;

impl NameIndex {
    /// An index with room for `n` names before it grows.
    pub(crate) fn with_capacity(n: usize) -> Self {
        let mut index = NameIndex::default();
        if n > 0 {
            index.slots = vec![EMPTY; (2 * n).next_power_of_two()];
        }
        index
    }

    fn start(&self, name: &str) -> usize {
        self.hasher.hash_one(name) as usize & (self.slots.len() - 1)
    }

    /// The position of `name`.
    pub(crate) fn get<'a>(&self, name: &str, name_of: impl Fn(u32) -> &'a str) -> Option<u32> {
        if self.slots.is_empty() {
            return None;
        }
        let mask = self.slots.len() - 1;
        let mut i = self.start(name);
        loop {
            match self.slots[i] {
                EMPTY => return None,
                v if name_of(v) == name => return Some(v),
                _ => i = (i + 1) & mask,
            }
        }
    }

    /// Adds `name` at position `value` (below `u32::MAX`); when `name` is
    /// there already, leaves it and returns its position.
    pub(crate) fn insert<'a>(
        &mut self,
        name: &str,
        value: u32,
        name_of: impl Fn(u32) -> &'a str,
    ) -> Option<u32> {
        debug_assert!(value != EMPTY);
        if let Some(v) = self.get(name, &name_of) {
            return Some(v);
        }
        if 2 * (self.len + 1) > self.slots.len() {
            self.grow(&name_of);
        }
        let mask = self.slots.len() - 1;
        let mut i = self.start(name);
        while self.slots[i] != EMPTY {
            i = (i + 1) & mask;
        }
        self.slots[i] = value;
        self.len += 1;
        None
    }

    fn grow<'a>(&mut self, name_of: &impl Fn(u32) -> &'a str) {
        let old = std::mem::take(&mut self.slots);
        self.slots = vec![EMPTY; (2 * old.len()).max(8)];
        let mask = self.slots.len() - 1;
        for v in old.into_iter().filter(|&v| v != EMPTY) {
            let mut i = self.start(name_of(v));
            while self.slots[i] != EMPTY {
                i = (i + 1) & mask;
            }
            self.slots[i] = v;
        }
    }

    /// The heap bytes the index holds.
    #[cfg(test)]
    pub(crate) fn heap_bytes(&self) -> usize {
        self.slots.capacity() * std::mem::size_of::<u32>()
    }
}

/// Any two indexes compare equal: an index follows from the names it
/// indexes, which the model compares.
impl PartialEq for NameIndex {
    fn eq(&self, _: &NameIndex) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::NameIndex;

    #[test]
    fn finds_every_name_and_keeps_the_first_of_two() {
        let names: Vec<String> = (0..1000).map(|i| format!("n{i}")).collect();
        let name_of = |v: u32| names[v as usize].as_str();
        let mut index = NameIndex::with_capacity(3);
        for (i, n) in names.iter().enumerate() {
            assert_eq!(index.insert(n, i as u32, name_of), None);
        }
        for (i, n) in names.iter().enumerate() {
            assert_eq!(index.get(n, name_of), Some(i as u32));
        }
        assert_eq!(index.get("n1000", name_of), None);
        assert_eq!(index.get("", name_of), None);
        assert_eq!(index.insert("n7", 3, name_of), Some(7));
        assert_eq!(NameIndex::default().get("a", name_of), None);
        // 4 bytes a slot, at most 4 slots a name.
        assert!(
            index.heap_bytes() <= 16 * names.len(),
            "{}",
            index.heap_bytes()
        );
    }
}
