//! The paired decimation's candidate queue (docs/math.md §12): for each vertex `u` its live
//! candidate collapses `u -> v` with their costs, and an indexed 4-ary min-heap of the
//! vertices keyed by their cheapest candidate. Popping gives the candidate that is least in
//! `(cost, u, v)` order (cost by `f64::total_cmp`) among all live ones, the order of one
//! global heap of candidates, without the stale entries such a heap accumulates: a
//! candidate whose cost changes is replaced in place, and a removed vertex's candidates go
//! with it.
//!
//! Written by hand: the indexed priority queues on crates.io (`priority-queue`,
//! `keyed_priority_queue`) find an element through a hash map, and the vertices here are
//! dense indices, so a position array does it without hashing.

/// Not in the heap.
const NONE: u32 = u32::MAX;
/// Children per heap node.
const D: usize = 4;

pub(crate) struct Queue {
    /// Each vertex's live candidates `(cost, v)`, in no order.
    cand: Vec<Vec<(f64, u32)>>,
    /// Each vertex's least candidate, by `(cost, v)`; meaningful while the vertex is in
    /// the heap.
    best: Vec<(f64, u32)>,
    /// The vertices with a candidate, as a 4-ary min-heap on `(best cost, vertex)`.
    heap: Vec<u32>,
    /// Each vertex's position in `heap`, or `NONE`.
    pos: Vec<u32>,
}

impl Queue {
    /// An empty queue over `n` vertices.
    pub fn new(n: usize) -> Self {
        Queue {
            cand: vec![Vec::new(); n],
            best: vec![(0.0, 0); n],
            heap: Vec::new(),
            pos: vec![NONE; n],
        }
    }

    /// Sets the cost of the candidate `u -> v` (adding it if absent) without reordering
    /// the heap; [`Queue::refresh`] of `u` must follow before the next pop.
    pub fn set(&mut self, u: usize, v: u32, cost: f64) {
        let c = &mut self.cand[u];
        match c.iter_mut().find(|e| e.1 == v) {
            Some(e) => e.0 = cost,
            None => c.push((cost, v)),
        }
    }

    /// Removes the candidate `u -> v` if present, without reordering (as for `set`).
    pub fn remove(&mut self, u: usize, v: u32) {
        let c = &mut self.cand[u];
        if let Some(i) = c.iter().position(|e| e.1 == v) {
            c.swap_remove(i);
        }
    }

    /// Removes every candidate of `u`, without reordering (as for `set`).
    pub fn clear(&mut self, u: usize) {
        self.cand[u].clear();
    }

    /// Puts `u` where its candidates now place it: out of the heap when it has none.
    pub fn refresh(&mut self, u: usize) {
        let Some(&first) = self.cand[u].first() else {
            if self.pos[u] != NONE {
                self.take(self.pos[u] as usize);
            }
            return;
        };
        let b = self.cand[u].iter().fold(first, |b, &e| {
            if (e.0.total_cmp(&b.0)).then(e.1.cmp(&b.1)).is_lt() {
                e
            } else {
                b
            }
        });
        self.best[u] = b;
        let i = match self.pos[u] {
            NONE => {
                self.heap.push(u as u32);
                self.heap.len() - 1
            }
            p => p as usize,
        };
        self.pos[u] = i as u32;
        let i = self.up(i);
        self.down(i);
    }

    /// The least live candidate `(cost, u, v)`, removed from the queue.
    pub fn pop(&mut self) -> Option<(f64, u32, u32)> {
        let &u = self.heap.first()?;
        let (cost, v) = self.best[u as usize];
        self.remove(u as usize, v);
        self.refresh(u as usize);
        Some((cost, u, v))
    }

    /// Whether heap vertex `a` comes before heap vertex `b`.
    fn less(&self, a: u32, b: u32) -> bool {
        let (x, y) = (self.best[a as usize].0, self.best[b as usize].0);
        x.total_cmp(&y).then(a.cmp(&b)).is_lt()
    }

    fn place(&mut self, i: usize, u: u32) {
        self.heap[i] = u;
        self.pos[u as usize] = i as u32;
    }

    fn up(&mut self, mut i: usize) -> usize {
        let u = self.heap[i];
        while i > 0 {
            let p = (i - 1) / D;
            if !self.less(u, self.heap[p]) {
                break;
            }
            self.place(i, self.heap[p]);
            i = p;
        }
        self.place(i, u);
        i
    }

    fn down(&mut self, mut i: usize) {
        let u = self.heap[i];
        let n = self.heap.len();
        loop {
            let first = D * i + 1;
            if first >= n {
                break;
            }
            let mut m = first;
            for c in first + 1..(first + D).min(n) {
                if self.less(self.heap[c], self.heap[m]) {
                    m = c;
                }
            }
            if !self.less(self.heap[m], u) {
                break;
            }
            self.place(i, self.heap[m]);
            i = m;
        }
        self.place(i, u);
    }

    /// Takes the vertex at heap position `i` out of the heap.
    fn take(&mut self, i: usize) {
        let u = self.heap[i];
        self.pos[u as usize] = NONE;
        let last = self.heap.pop().unwrap_or(u);
        if i < self.heap.len() {
            self.place(i, last);
            let i = self.up(i);
            self.down(i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against a sorted list of all live candidates, under random sets, removals, clears
    /// and pops with many equal costs.
    #[test]
    fn pops_in_the_order_of_one_sorted_list() {
        let n = 40;
        let mut q = Queue::new(n);
        let mut all: Vec<(f64, u32, u32)> = Vec::new();
        let mut s = 12345u64;
        let mut rnd = |m: u64| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s % m
        };
        for _ in 0..20_000 {
            let u = rnd(n as u64) as usize;
            let v = rnd(n as u64) as u32;
            match rnd(10) {
                0..=4 => {
                    let c = rnd(8) as f64 * 0.5;
                    q.set(u, v, c);
                    q.refresh(u);
                    all.retain(|e| (e.1, e.2) != (u as u32, v));
                    all.push((c, u as u32, v));
                }
                5 => {
                    q.remove(u, v);
                    q.refresh(u);
                    all.retain(|e| (e.1, e.2) != (u as u32, v));
                }
                6 => {
                    q.clear(u);
                    q.refresh(u);
                    all.retain(|e| e.1 != u as u32);
                }
                _ => {
                    all.sort_by(|a, b| a.0.total_cmp(&b.0).then((a.1, a.2).cmp(&(b.1, b.2))));
                    let want = (!all.is_empty()).then(|| all.remove(0));
                    assert_eq!(q.pop(), want);
                }
            }
        }
    }
}
