/**
 * The WASM module, compiled once on the main thread and handed to every
 * farm worker (`WebAssembly.Module` can be posted), so starting an
 * environment, its helpers or the checker costs an instantiation, not a
 * download and a compile each. Compiling is not running: the main thread
 * still never runs the engine or the physics. `compileStreaming` compiles
 * while the bytes arrive; a server that sends the wrong MIME type gets the
 * slower fallback instead of an error.
 */
import wasmUrl from '../wasm/pkg/creature_farm_bg.wasm?url';

let compiled: Promise<WebAssembly.Module> | null = null;

async function compile(): Promise<WebAssembly.Module> {
  const response = await fetch(wasmUrl);
  if (!response.ok) throw new Error(`${wasmUrl}: HTTP ${response.status} ${response.statusText}`);
  const type = response.headers.get('content-type') ?? '';
  if (typeof WebAssembly.compileStreaming === 'function' && type.startsWith('application/wasm')) {
    return WebAssembly.compileStreaming(response);
  }
  return WebAssembly.compile(await response.arrayBuffer());
}

/** The compiled module (compiled on first call; later calls share it). A failure is not cached. */
export function compiledModule(): Promise<WebAssembly.Module> {
  if (!compiled) {
    compiled = compile();
    compiled.catch(() => {
      compiled = null;
    });
  }
  return compiled;
}
