//! f allocates nothing in the hot path (issue 6): once its `Loads` buffer has been used,
//! `state_derivative_into` — what the finite-difference state matrix and the RK4
//! integrator call thousands of times — makes no heap allocation. Counted with a global
//! allocator that tallies every allocation of this test binary (one test, so no other
//! thread allocates meanwhile).

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use aerostab::model::loads::Loads;
use aerostab::model::{state_derivative_into, ElementDamping};
use aerostab::trim::trim;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn state_derivative_allocates_nothing_after_the_first_call() {
    // Both added-mass forms and a height-varying wind: every branch of f.
    let sheared: &[&str] = &[
        "aerostat.added_mass.form=relative",
        "environment.wind.profile=power_law",
        "environment.wind.reference_height=10",
        "environment.wind.exponent=0.14",
    ];
    for set in [&[][..], sheared] {
        let (case, model) = common::baseline(set);
        let t = trim(&model, 10.0, &case.settings.trim).expect("trim starts");
        assert!(t.converged(), "{:?}", t.message);
        let damping = ElementDamping::at_trim(model.tether(), model.gravity, &vec![3000.0; model.tether().elements]);
        let mut x = t.state.clone();
        let mut xdot = vec![0.0; x.len()];
        let mut buffer = Loads::default();
        let start = ALLOCATIONS.load(Ordering::SeqCst);
        state_derivative_into(&model, &damping, 10.0, &x, &mut xdot, &mut buffer);
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        // The counter works: the first call grows the empty buffer.
        assert!(before > start, "the first call should allocate the buffer");
        for k in 0..100 {
            let i = k % x.len();
            x[i] += 1e-3;
            state_derivative_into(&model, &damping, 10.0, &x, &mut xdot, &mut buffer);
        }
        let during = ALLOCATIONS.load(Ordering::SeqCst) - before;
        assert_eq!(during, 0, "{set:?}: {during} allocations in 100 evaluations of f");
        assert!(xdot.iter().all(|v| v.is_finite()));
    }
}
