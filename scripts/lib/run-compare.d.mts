/** The WASM environment's methods the page's turbo stepping uses. */
export interface SteppableEnvironment {
  beginGeneration(): void;
  populationSize(): number;
  evaluateRange(
    start: number,
    end: number,
  ): { readonly fitness: Float64Array; readonly flags: Uint8Array; readonly creatureSteps: number; free(): void };
  advance(fitness: Float64Array, flags: Uint8Array, creatureSteps: number): unknown;
}

export function evolveWasm(env: SteppableEnvironment, n: number): void;

export function comparableRun(run: string | object): {
  generations: number;
  champion: unknown;
  statistics: unknown[];
  checkpoint: string | undefined;
};
