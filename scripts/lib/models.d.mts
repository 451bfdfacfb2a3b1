/** The folder of the example models (`web/public/models`). */
export const MODELS_DIR: string;
/** Every example model's file name, in the order the page lists them. */
export const MODEL_FILES: readonly string[];
/** The bytes of one example model. */
export function readModel(file: string): Uint8Array;
