//! Tables (model description and value-reference handles) of a model that is generic over its
//! channel count `K`, built once per count. A `static` inside a generic function is shared by
//! every `K`, hence one cell per count.

use std::sync::{Mutex, OnceLock};

/// Lock-free cells for the shipped counts (4 and 15, read on every step); any other count
/// (tests) is built once and leaked into a small registry.
pub(crate) struct PerK<T: 'static> {
    k4: OnceLock<T>,
    k15: OnceLock<T>,
    other: Mutex<Vec<(usize, &'static T)>>,
}

impl<T: Send + Sync + 'static> PerK<T> {
    pub(crate) const fn new() -> Self {
        PerK {
            k4: OnceLock::new(),
            k15: OnceLock::new(),
            other: Mutex::new(Vec::new()),
        }
    }

    /// The table of count `k`, built with `build(k)` on first use.
    pub(crate) fn get(&'static self, k: usize, build: fn(usize) -> T) -> &'static T {
        match k {
            4 => self.k4.get_or_init(|| build(4)),
            15 => self.k15.get_or_init(|| build(15)),
            _ => {
                let mut reg = self.other.lock().unwrap_or_else(|e| e.into_inner());
                if let Some((_, t)) = reg.iter().find(|(n, _)| *n == k) {
                    return t;
                }
                let t: &'static T = Box::leak(Box::new(build(k)));
                reg.push((k, t));
                t
            }
        }
    }
}
