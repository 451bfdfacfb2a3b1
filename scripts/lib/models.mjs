// The example rigged models kept in the repository, in one place for the
// tests, benchmarks and scripts that import them.
//
// They live in `web/public/models/` (so the page can offer them as "try an
// example model"), with their sources, authors and licences in
// `web/public/models/LICENSES.md`. Nothing reads a folder outside the
// checkout: a clone of this repository alone has everything its tests need
// (`scripts/check-imports.mjs` refuses a path to the sibling `shared` folder).

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from './run.mjs';

/** The folder of the example models. */
export const MODELS_DIR = join(ROOT, 'web', 'public', 'models');

/** Every example model's file name, in the order the page lists them. */
export const MODEL_FILES = [
  'RiggedSimple.glb',
  'RiggedFigure.glb',
  'spider-animations.glb',
  'dog.glb',
  'dragon-animations.glb',
  'bird-animations.glb',
  'snake-animations.glb',
];

/** The bytes of one example model (`file` as in MODEL_FILES). */
export function readModel(file) {
  return new Uint8Array(readFileSync(join(MODELS_DIR, file)));
}
