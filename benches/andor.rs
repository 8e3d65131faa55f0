//! GENERATE-AND-OR-GRAPH on the complete graph of N parts with every
//! decomposition feasible (the network case of Table 3): (3^N + 1)/2 − 2^N
//! decompositions analysed. Ids `andor/network-complete/N` (and `-pruned`).

use apart::relational::complexity::{Connectivity, closed_form, model};
use apart::relational::{FeasibilitySpec, GenerateOptions, TreeShape, generate_and_or_graph};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use num_traits::ToPrimitive;
use std::time::Duration;

fn network(c: &mut Criterion) {
    let mut g = c.benchmark_group("andor");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(10));
    let spec = FeasibilitySpec::shape(TreeShape::Network);
    for n in [8usize, 10, 12, 14] {
        let m = model(Connectivity::Complete, n);
        let d = closed_form(Connectivity::Complete, TreeShape::Network, n)
            .to_u64()
            .unwrap();
        g.throughput(Throughput::Elements(d));
        g.bench_with_input(BenchmarkId::new("network-complete", n), &n, |b, _| {
            b.iter(|| {
                generate_and_or_graph(&m, &spec, GenerateOptions::default())
                    .unwrap()
                    .analysed
            })
        });
        g.bench_with_input(
            BenchmarkId::new("network-complete-pruned", n),
            &n,
            |b, _| {
                b.iter(|| {
                    generate_and_or_graph(
                        &m,
                        &spec,
                        GenerateOptions {
                            prune: true,
                            ..GenerateOptions::default()
                        },
                    )
                    .unwrap()
                    .analysed
                })
            },
        );
    }
    // The paper's implementation on a real model: local cones and mechanical inspection.
    let fig3 = apart::io::relational::parse_model(include_str!(
        "../fixtures/relational/fig3_cap_stick.json"
    ))
    .unwrap();
    g.throughput(Throughput::Elements(17));
    g.bench_function("figure3-local", |b| {
        b.iter(|| {
            generate_and_or_graph(
                &fig3,
                &FeasibilitySpec::default(),
                GenerateOptions::default(),
            )
            .unwrap()
            .analysed
        })
    });
    g.finish();
}

criterion_group!(benches, network);
criterion_main!(benches);
