//! Reusable `u32` scratch buffers for the linear-time searches.
//!
//! A search over a graph with a million arcs needs some 50 MB of index
//! arrays. Allocating them afresh on every call costs a page fault per 4 KB
//! (the allocator hands large blocks back to the system when they are
//! freed), which on this kind of machine was a third of the planarity
//! test's time at 1M arcs. Buffers given back here are kept per thread and
//! handed out again, already mapped. At most [`MAX_BUFFERS`] buffers of
//! [`MAX_TOTAL`] elements in all are kept, so the memory held is bounded
//! (and is only ever the size of the largest graph searched so far).

use std::cell::RefCell;

/// Buffers below this many elements (64 KiB) are neither kept nor looked
/// for: the allocator serves them from memory already mapped, and for the
/// many small graphs of a plantri file the pool's bookkeeping cost a third
/// of the planarity test.
const MIN_KEPT: usize = 1 << 14;
/// Most buffers kept per thread.
const MAX_BUFFERS: usize = 48;
/// Most `u32` elements kept per thread (256 MiB).
const MAX_TOTAL: usize = 1 << 26;

thread_local! {
    static POOL: RefCell<Vec<Vec<u32>>> = const { RefCell::new(Vec::new()) };
}

/// An empty vector with room for `cap` elements: a kept buffer when one is
/// large enough (the smallest such), else newly allocated.
pub(crate) fn take_empty(cap: usize) -> Vec<u32> {
    if cap < MIN_KEPT {
        return Vec::with_capacity(cap);
    }
    let kept = POOL.with(|p| {
        let mut p = p.borrow_mut();
        let best = p
            .iter()
            .enumerate()
            .filter(|(_, b)| b.capacity() >= cap)
            .min_by_key(|(_, b)| b.capacity())
            .map(|(i, _)| i);
        best.map(|i| p.swap_remove(i))
    });
    match kept {
        Some(mut v) => {
            v.clear();
            v
        }
        None => Vec::with_capacity(cap),
    }
}

/// A vector of `len` copies of `value` (see [`take_empty`]).
pub(crate) fn take(len: usize, value: u32) -> Vec<u32> {
    let mut v = take_empty(len);
    v.resize(len, value);
    v
}

/// A vector holding `items` (see [`take_empty`]).
pub(crate) fn take_from(items: impl ExactSizeIterator<Item = u32>) -> Vec<u32> {
    let mut v = take_empty(items.len());
    v.extend(items);
    v
}

/// Gives a buffer back for later [`take`]s on this thread (dropped instead
/// when the pool is full; a smaller kept buffer may make room for it).
pub(crate) fn give(v: Vec<u32>) {
    if v.capacity() < MIN_KEPT {
        return;
    }
    POOL.with(|p| {
        let mut p = p.borrow_mut();
        let total: usize = p.iter().map(Vec::capacity).sum();
        if p.len() < MAX_BUFFERS && total + v.capacity() <= MAX_TOTAL {
            p.push(v);
        } else if let Some((i, small)) = p.iter().enumerate().min_by_key(|(_, b)| b.capacity()) {
            if small.capacity() < v.capacity()
                && total - small.capacity() + v.capacity() <= MAX_TOTAL
            {
                p[i] = v;
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buffers_come_back_filled_as_asked() {
        let mut a = take(MIN_KEPT + 1000, 7);
        assert!(a.iter().all(|&x| x == 7) && a.len() == MIN_KEPT + 1000);
        a[3] = 1;
        let cap = a.capacity();
        give(a);
        let b = take(MIN_KEPT + 500, 9);
        assert_eq!(b.len(), MIN_KEPT + 500);
        assert!(b.iter().all(|&x| x == 9));
        assert_eq!(b.capacity(), cap, "the kept buffer is reused");
        let c = take_from([1u32, 2, 3].into_iter());
        assert_eq!(c, vec![1, 2, 3]);
        give(b);
        give(c);
    }
}
