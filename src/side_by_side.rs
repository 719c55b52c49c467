//! Two pieces of work at once: on two threads natively, one after the other in a browser
//! (wasm32 in a web page has no threads to spawn).

/// Runs `first` and `second`, on two threads where there are threads, and returns both
/// results; a panic in either is resumed here.
pub fn join<A: Send, B: Send>(
    first: impl FnOnce() -> A + Send,
    second: impl FnOnce() -> B + Send,
) -> (A, B) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        std::thread::scope(|scope| {
            let first = scope.spawn(first);
            let second = second();
            let first = first
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
            (first, second)
        })
    }
    #[cfg(target_arch = "wasm32")]
    {
        (first(), second())
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn both_results_come_back_in_order() {
        assert_eq!(super::join(|| 1 + 1, || "two"), (2, "two"));
    }
}
