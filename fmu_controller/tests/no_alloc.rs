//! A controller step does not touch the heap (all buffers are preallocated).

mod common;

use common::Inst;
use fmu_controller::{Homeokinesis15, Homeokinetic, HomeokineticParams};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn steps_do_not_allocate() {
    // Plain type, with the ridge path (a_init tiny) and the exact path, both averaging modes.
    for (a_init, avg_out) in [(1.0, false), (1e-9, false), (1.0, true)] {
        let p = HomeokineticParams {
            a_init,
            s4avg: 5,
            s4delay: 2,
            average_outputs: avg_out,
            ..Default::default()
        };
        let mut c = Homeokinetic::new(15, p).unwrap();
        let mut x = vec![0.0; 15];
        let mut y = vec![0.0; 15];
        let before = ALLOCS.load(Ordering::SeqCst);
        for k in 0..200 {
            for (i, xi) in x.iter_mut().enumerate() {
                *xi = 0.7 * y[i] + ((k * 15 + i) as f64).sin() * 0.1;
            }
            c.step(&x, &mut y);
        }
        assert_eq!(
            ALLOCS.load(Ordering::SeqCst) - before,
            0,
            "a_init {a_init} avg_out {avg_out}"
        );
    }
    // Through the Model hooks.
    let mut inst = Inst::<Homeokinesis15>::new(|_| {}).unwrap();
    let v = Homeokinesis15::vars();
    let before = ALLOCS.load(Ordering::SeqCst);
    for k in 0..200 {
        for i in 0..15 {
            let x = 0.7 * inst.values.real(v.y[i]) + ((k * 15 + i) as f64).sin() * 0.1;
            inst.values.set_real(v.x[i], x);
        }
        inst.step(0.1);
    }
    assert_eq!(
        ALLOCS.load(Ordering::SeqCst) - before,
        0,
        "do_step allocated"
    );
}
