//! Unit tests of `genome.rs` (kept apart so the genome code stays short).
use super::*;

fn cfg(mode: InitialConnection, hidden: usize) -> NeatConfig {
    NeatConfig {
        initial_connection: mode,
        initial_hidden: hidden,
        ..NeatConfig::default()
    }
}

#[test]
fn initial_layouts() {
    let mut rng = Rng::seed_from_u64(1);
    let g = Genome::initial(&cfg(InitialConnection::Full, 0), 2, 1, &mut rng);
    assert_eq!(g.nodes().len(), 4);
    assert_eq!(g.connections().len(), 3);
    g.validate_for(false).expect("valid");

    let g = Genome::initial(&cfg(InitialConnection::FullNoDirect, 1), 31, 60, &mut rng);
    assert_eq!(g.nodes().len(), 31 + 1 + 60 + 1);
    assert_eq!(g.connections().len(), 32 + 60);
    assert_eq!(g.hidden_count(), 1);
    g.validate_for(false).expect("valid");

    let g = Genome::initial(&cfg(InitialConnection::Full, 1), 3, 2, &mut rng);
    assert_eq!(g.connections().len(), 4 * 3 + 2);
    let g = Genome::initial(&cfg(InitialConnection::Empty, 0), 3, 2, &mut rng);
    assert!(g.connections().is_empty());
    g.validate().expect("valid");

    let mut c = cfg(InitialConnection::Partial, 0);
    c.initial_connection_fraction = 0.5;
    let g = Genome::initial(&c, 20, 20, &mut rng);
    let n = g.connections().len();
    assert!(n > 100 && n < 320, "{n}");
    // Same pair, same innovation, whatever subset was kept.
    for conn in g.connections() {
        assert_eq!(conn.innovation, conn.from * 20 + (conn.to - 21));
    }
}

#[test]
fn validate_catches_bad_genomes() {
    let mut rng = Rng::seed_from_u64(1);
    let good = Genome::initial(&cfg(InitialConnection::Full, 1), 2, 1, &mut rng);
    let mut g = good.clone();
    g.connections[1].to = 99;
    assert_eq!(
        g.validate().unwrap_err().to_string(),
        "connections[1].to: node 99 does not exist"
    );
    let mut g = good.clone();
    g.connections[0].to = 0;
    assert!(g
        .validate()
        .unwrap_err()
        .message
        .contains("input or the bias"));
    let mut g = good.clone();
    g.connections[2].weight = f32::NAN;
    assert_eq!(g.validate().unwrap_err().field, "connections[2].weight");
    let mut g = good.clone();
    g.connections[2].innovation = g.connections[1].innovation;
    assert!(g
        .validate()
        .unwrap_err()
        .message
        .contains("duplicated or out of order"));
    let mut g = good.clone();
    let dup = g.connections[0];
    g.connections.push(ConnectionGene {
        innovation: 100,
        ..dup
    });
    assert!(g
        .validate()
        .unwrap_err()
        .message
        .contains("duplicate connection"));
    let mut g = good.clone();
    g.nodes.push(g.nodes[4]);
    assert!(g.validate().unwrap_err().field.ends_with(".id"));
    let mut g = good.clone();
    g.nodes[3].kind = NodeKind::Hidden;
    assert_eq!(g.validate().unwrap_err().field, "nodes[3].kind");
    // A loop hidden -> hidden is structurally fine but not feed-forward.
    let mut g = good;
    g.connections.push(ConnectionGene {
        innovation: 200,
        from: 4,
        to: 4,
        weight: 1.0,
        enabled: true,
    });
    g.validate().expect("structurally valid");
    assert!(!g.is_acyclic());
    assert!(g.validate_for(false).unwrap_err().message.contains("cycle"));
    g.validate_for(true).expect("recurrent allowed");
}

#[test]
fn node_index_and_inserts() {
    let mut rng = Rng::seed_from_u64(1);
    let mut g = Genome::initial(&cfg(InitialConnection::Full, 0), 2, 1, &mut rng);
    g.insert_node(NodeGene {
        id: 10,
        kind: NodeKind::Hidden,
        activation: Activation::Tanh,
    });
    g.insert_node(NodeGene {
        id: 7,
        kind: NodeKind::Hidden,
        activation: Activation::Tanh,
    });
    assert_eq!(g.node_index(7), Some(4));
    assert_eq!(g.node_index(10), Some(5));
    assert_eq!(g.node_index(8), None);
    assert_eq!(g.node_index(2), Some(2));
    g.insert_connection(ConnectionGene {
        innovation: 1,
        from: 0,
        to: 7,
        weight: 0.0,
        enabled: true,
    });
    assert!(g.validate().is_err(), "innovation 1 is already used");
}
