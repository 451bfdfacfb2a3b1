//! Hard bounds on sizes, so that a hostile file or config can never make the
//! engine allocate without limit or loop for ever. Configs may set lower limits
//! for growth (`max_nodes`, `max_connections`); these are the ceilings.

/// Most genomes in a population.
pub const MAX_POPULATION: usize = 10_000;
/// Most input nodes of a genome (the creature tasks use 1 to 31).
pub const MAX_INPUTS: usize = 4_096;
/// Most output nodes of a genome (the creature tasks use 18 to 96).
pub const MAX_OUTPUTS: usize = 4_096;
/// Most nodes of one genome, of every kind.
pub const MAX_NODES: usize = 20_000;
/// Most connection genes of one genome.
pub const MAX_CONNECTIONS: usize = 200_000;
/// Most bytes of a file (JSON or binary) the loaders accept: 256 MiB.
pub const MAX_FILE_BYTES: usize = 256 << 20;
/// Most species a loaded population may declare.
pub const MAX_SPECIES: usize = MAX_POPULATION;
