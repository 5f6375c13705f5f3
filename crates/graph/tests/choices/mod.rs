//! Where the random choices of the test graph generators come from: [`steinitz_testkit::Rng`] for the fixed inputs
//! of the benchmarks and of tests over many graphs at once, [`Picks`] (made and shrunk by proptest) for property
//! tests, so that a failing case shrinks to a small graph.
#![allow(dead_code)]

use proptest::prelude::*;
use proptest::sample::Index;
use proptest::strategy::ValueTree;

/// A source of random choices for the graph generators.
pub trait Choices {
    /// A choice in `0..k` (`k > 0`).
    fn below(&mut self, k: usize) -> usize;
    /// True with probability `p`.
    fn chance(&mut self, p: f64) -> bool;
}

impl Choices for steinitz_testkit::Rng {
    fn below(&mut self, k: usize) -> usize {
        steinitz_testkit::Rng::below(self, k)
    }

    fn chance(&mut self, p: f64) -> bool {
        steinitz_testkit::Rng::chance(self, p)
    }
}

/// Choices proptest made: each takes the next index, reduced to the range asked for; once they run out every
/// choice is the first option (0, `false`). Shrinking moves the indices towards 0, so towards those first options.
#[derive(Clone, Debug)]
pub struct Picks {
    picks: Vec<Index>,
    next: usize,
}

impl Choices for Picks {
    fn below(&mut self, k: usize) -> usize {
        let choice = self.picks.get(self.next).map_or(0, |i| i.index(k));
        self.next += 1;
        choice
    }

    fn chance(&mut self, p: f64) -> bool {
        const STEPS: usize = 1 << 30;
        self.below(STEPS) as f64 / STEPS as f64 > 1.0 - p
    }
}

/// `len` choices for one generated case (a generator that asks for more gets first options for the rest).
pub fn picks(len: usize) -> impl Strategy<Value = Picks> {
    proptest::collection::vec(any::<Index>(), len).prop_map(|picks| Picks { picks, next: 0 })
}

/// `count` values of `strategy` drawn the same way on every run, for tests that check what a property test's
/// inputs are like as a whole (that its generator really makes every kind of case).
pub fn sample<S: Strategy>(strategy: &S, count: usize) -> Vec<S::Value> {
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    (0..count)
        .map(|_| {
            strategy
                .new_tree(&mut runner)
                .expect("the strategy makes a value")
                .current()
        })
        .collect()
}
