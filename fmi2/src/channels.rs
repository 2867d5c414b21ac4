//! [`PerCount`]: the static tables (model description, handles) of a model that is generic in
//! its channel count, built once per count.
//!
//! A `static` inside a generic function is one for all instantiations, so a model type
//! `Model<const K: usize>` cannot keep its table in a plain `OnceLock`: the cell is keyed by
//! the count. Counts below [`PerCount::DIRECT`] (every count a robot is likely to have) get
//! their own lock-free cell, as the table is read on every step; a larger count is built once
//! and kept in a small locked registry.

use std::sync::{Mutex, OnceLock};

/// One table per channel count, each built on first use.
pub struct PerCount<T: 'static> {
    direct: [OnceLock<T>; PerCount::<()>::DIRECT],
    other: Mutex<Vec<(usize, &'static T)>>,
}

impl<T> PerCount<T> {
    /// Counts below this one have a lock-free cell.
    pub const DIRECT: usize = 64;

    /// An empty cell, for a `static`.
    pub const fn new() -> Self {
        PerCount {
            direct: [const { OnceLock::new() }; PerCount::<()>::DIRECT],
            other: Mutex::new(Vec::new()),
        }
    }
}

impl<T: Send + Sync + 'static> PerCount<T> {
    /// The table of count `n`, built with `build(n)` on first use.
    pub fn get(&'static self, n: usize, build: impl FnOnce(usize) -> T) -> &'static T {
        if let Some(cell) = self.direct.get(n) {
            return cell.get_or_init(|| build(n));
        }
        let mut reg = self.other.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, t)) = reg.iter().find(|(k, _)| *k == n) {
            return t;
        }
        // Leaked on purpose: a table lives as long as the loaded library.
        let t: &'static T = Box::leak(Box::new(build(n)));
        reg.push((n, t));
        t
    }
}

impl<T> Default for PerCount<T> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::PerCount;

    #[test]
    fn one_table_per_count_built_once() {
        static CELL: PerCount<Vec<usize>> = PerCount::new();
        let a = CELL.get(3, |n| vec![n; n]);
        let b = CELL.get(3, |_| unreachable!("built twice"));
        assert!(std::ptr::eq(a, b));
        assert_eq!(CELL.get(200, |n| vec![n]), &vec![200]);
        assert!(std::ptr::eq(
            CELL.get(200, |_| unreachable!()),
            CELL.get(200, |_| vec![])
        ));
        assert_eq!(CELL.get(4, |n| vec![n]), &vec![4]);
    }
}
