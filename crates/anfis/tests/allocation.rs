//! No allocation inside the epoch loop: a counting global allocator, switched on by the
//! observer between epoch 2 and the last epoch (this thread only).

use core::alloc::{GlobalAlloc, Layout};
use core::cell::Cell;
use std::alloc::System;

use fuzzymap_anfis::{
    genfis_grid, train, AnfisOptions, Control, EpochRecord, Lse, Method, MfType, Observer,
    OutputType,
};

use crate::common::{data, MG_CHK, MG_TRN};

struct Counting;

thread_local! {
    static ON: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; the counters are const-initialised thread
// locals, which do not allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if ON.with(Cell::get) {
            COUNT.with(|c| c.set(c.get() + 1));
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

struct Window {
    from: usize,
    to: usize,
}

impl Observer for Window {
    fn on_epoch(&mut self, r: &EpochRecord) -> Control {
        if r.epoch == self.from {
            COUNT.with(|c| c.set(0));
            ON.with(|o| o.set(true));
        }
        if r.epoch == self.to {
            ON.with(|o| o.set(false));
        }
        Control::Continue
    }
}

#[test]
fn epoch_loop_does_not_allocate() {
    // The counter works.
    ON.with(|o| o.set(true));
    let probe = core::hint::black_box(vec![1u8; 3]);
    ON.with(|o| o.set(false));
    assert!(COUNT.with(Cell::get) >= 1 && probe.len() == 3);
    let trn = data(MG_TRN, "mg_train.csv");
    let chk = data(MG_CHK, "mg_check.csv");
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    for (method, lse, editor) in [
        (Method::Hybrid, Lse::Ridge, false),
        (Method::Hybrid, Lse::Recursive, false),
        (Method::Backprop, Lse::Ridge, false),
        (Method::Hybrid, Lse::Ridge, true),
    ] {
        let opts = AnfisOptions {
            epochs: 12,
            method,
            lse,
            editor_mode: editor,
            ..AnfisOptions::default()
        };
        let mut w = Window { from: 2, to: 12 };
        train(&init, &trn, Some(&chk), &opts, &mut w).unwrap();
        let n = COUNT.with(Cell::get);
        assert_eq!(n, 0, "{method:?} {lse:?} editor {editor}: {n} allocations");
    }
}
