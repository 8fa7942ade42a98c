//! The parallel loop of the grid analyses (basins, Markov-chain rows): compute every item a
//! resumed run has not done yet, each thread with its own workspace, on a given number of
//! threads or on all of them.

use rayon::prelude::*;

/// `item(workspace, i)` for every `i < len` whose `done[i]` is empty, in parallel (`threads`
/// workers, or rayon's default), with one `init()` workspace per worker and at least
/// `min_len` items a task; the items of `done` are kept as they are.
pub(crate) fn fill_missing<T, S>(
    len: usize,
    done: &[Option<T>],
    threads: Option<usize>,
    min_len: usize,
    init: impl Fn() -> S + Sync + Send,
    item: impl Fn(&mut S, usize) -> T + Sync + Send,
) -> Vec<T>
where
    T: Clone + Send,
{
    let todo: Vec<usize> = (0..len).filter(|&i| done.get(i).is_none_or(|c| c.is_none())).collect();
    let work = || -> Vec<(usize, T)> {
        todo.par_iter().with_min_len(min_len).map_init(&init, |s, &i| (i, item(s, i))).collect()
    };
    let fresh = match threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map(|pool| pool.install(work))
            .unwrap_or_else(|_| work()),
        None => work(),
    };
    let mut all: Vec<Option<T>> = (0..len).map(|i| done.get(i).cloned().flatten()).collect();
    for (i, v) in fresh {
        all[i] = Some(v);
    }
    all.into_iter().map(|v| v.expect("every item computed")).collect()
}
