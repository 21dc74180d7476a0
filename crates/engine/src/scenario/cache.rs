//! A small least-recently-used cache: the engine keeps the packs of the last few samples
//! (a state's five shipped samples, a figure's pack set) and forgets older ones, so that a
//! long session or a figure over many packs does not hold every pack it ever loaded.

use std::collections::VecDeque;

/// Packs (with their neighbour lists, builders and previous solutions) the engine keeps.
pub const PACK_CACHE_CAPACITY: usize = 8;

/// At most `capacity` values by key, the least recently used evicted first. A linear scan:
/// the capacity is a handful of entries, each holding a whole pack.
pub struct Lru<K, V> {
    capacity: usize,
    /// Least recently used first.
    items: VecDeque<(K, V)>,
}

impl<K: PartialEq, V> Lru<K, V> {
    /// An empty cache holding at most `capacity` (≥ 1) values.
    pub fn new(capacity: usize) -> Lru<K, V> {
        Lru {
            capacity: capacity.max(1),
            items: VecDeque::new(),
        }
    }

    /// The value of `key`, marked most recently used; made by `make` (evicting the least
    /// recently used value when full) if absent. An error of `make` leaves the cache as it
    /// was.
    pub fn get_or_try_insert<E>(
        &mut self,
        key: K,
        make: impl FnOnce() -> Result<V, E>,
    ) -> Result<&mut V, E> {
        match self.items.iter().position(|(k, _)| *k == key) {
            Some(i) => {
                let item = self.items.remove(i).expect("position is in range");
                self.items.push_back(item);
            }
            None => {
                let v = make()?;
                if self.items.len() == self.capacity {
                    self.items.pop_front();
                }
                self.items.push_back((key, v));
            }
        }
        Ok(&mut self.items.back_mut().expect("just pushed").1)
    }

    /// Whether `key` is cached (does not change the order).
    #[cfg(test)]
    pub fn contains(&self, key: &K) -> bool {
        self.items.iter().any(|(k, _)| k == key)
    }

    /// Number of cached values.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Every cached value, least recently used first.
    pub fn values_mut(&mut self) -> impl Iterator<Item = &mut V> {
        self.items.iter_mut().map(|(_, v)| v)
    }

    /// Forget everything.
    pub fn clear(&mut self) {
        self.items.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn insert(c: &mut Lru<u32, u32>, k: u32, made: &mut Vec<u32>) -> u32 {
        *c.get_or_try_insert(k, || {
            made.push(k);
            Ok::<_, ()>(10 * k)
        })
        .unwrap()
    }

    #[test]
    fn the_least_recently_used_value_is_evicted_when_full() {
        let mut c = Lru::new(3);
        let mut made = Vec::new();
        for k in [1, 2, 3] {
            assert_eq!(insert(&mut c, k, &mut made), 10 * k);
        }
        // A hit makes 1 the most recent and builds nothing.
        assert_eq!(insert(&mut c, 1, &mut made), 10);
        assert_eq!(made, [1, 2, 3]);
        // A fourth key evicts 2, the least recently used, and keeps the capacity.
        insert(&mut c, 4, &mut made);
        assert_eq!(c.len(), 3);
        assert!(!c.contains(&2));
        assert!(c.contains(&1) && c.contains(&3) && c.contains(&4));
        // 2 is built again when asked for: it evicts 3.
        insert(&mut c, 2, &mut made);
        assert_eq!(made, [1, 2, 3, 4, 2]);
        assert!(!c.contains(&3));
    }

    #[test]
    fn a_failed_build_leaves_the_cache_unchanged() {
        let mut c: Lru<u32, u32> = Lru::new(1);
        c.get_or_try_insert(1, || Ok::<_, ()>(1)).unwrap();
        assert!(c.get_or_try_insert(2, || Err(())).is_err());
        assert!(c.contains(&1) && c.len() == 1);
    }
}
