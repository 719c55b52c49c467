//! Decompositions per second: matrix → ZYZ angles (the lecture's convention), matrix → ZYX,
//! and matrix → axis-angle, over a fixed set of uniformly random rotations. SciPy's
//! vectorised `Rotation.as_euler('ZYZ')` does about 1 M/s on this machine.

use criterion::{Criterion, Throughput, black_box, criterion_group, criterion_main};
use eulerlab::math::{AxisAngle, Sequence};
use glam::{DMat3, DQuat};

/// 1024 rotations, uniform on SO(3), from a fixed linear congruential generator.
fn rotations() -> Vec<DMat3> {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..1024)
        .map(|_| {
            let (u, a, b) = (
                next(),
                next() * std::f64::consts::TAU,
                next() * std::f64::consts::TAU,
            );
            let (r1, r2) = ((1.0 - u).sqrt(), u.sqrt());
            DMat3::from_quat(DQuat::from_xyzw(
                r1 * a.sin(),
                r1 * a.cos(),
                r2 * b.sin(),
                r2 * b.cos(),
            ))
        })
        .collect()
}

fn decompositions(c: &mut Criterion) {
    let input = rotations();
    let mut group = c.benchmark_group("decompose");
    group.throughput(Throughput::Elements(input.len() as u64));
    for sequence in [Sequence::ZYZ, Sequence::ZYX] {
        group.bench_function(sequence.name(), |b| {
            b.iter(|| {
                for r in &input {
                    black_box(sequence.decompose(black_box(r)));
                }
            })
        });
    }
    group.bench_function("axis-angle", |b| {
        b.iter(|| {
            for r in &input {
                black_box(AxisAngle::from_matrix(black_box(r)));
            }
        })
    });
    group.finish();
}

criterion_group!(benches, decompositions);
criterion_main!(benches);
