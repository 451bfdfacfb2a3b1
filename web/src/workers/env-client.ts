/**
 * The page's handle on one environment worker: starts the module worker
 * with its settings, checks every message that comes back against
 * `protocol/env.ts`, and turns a crash of the worker itself into a fatal
 * `env/error`, so the page shows it and the rest keeps running. Resetting
 * an environment is `terminate()` and a new client.
 */
import { isEnvToMain, type EnvInit, type EnvToMain, type MainToEnv } from '../protocol/env';

export class EnvClient {
  private worker: Worker | null;

  constructor(
    init: EnvInit,
    private readonly onMessage: (msg: EnvToMain) => void,
  ) {
    const worker = new Worker(new URL('./env/env.worker.ts', import.meta.url), {
      type: 'module',
      name: `environment-${init.envId}`,
    });
    this.worker = worker;
    const envId = init.envId;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      if (this.worker !== worker) return;
      const data = event.data;
      if (!isEnvToMain(data)) {
        this.onMessage({
          type: 'env/error',
          envId,
          during: 'receiving a message',
          message: 'the environment worker sent a message of unknown shape',
          fatal: false,
        });
        return;
      }
      this.onMessage(data);
    };
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      if (this.worker !== worker) return;
      const where = event.filename ? ` (${event.filename}:${event.lineno}:${event.colno})` : '';
      this.terminate();
      this.onMessage({
        type: 'env/error',
        envId,
        during: 'running the environment worker',
        message: `${event.message || 'the worker failed to start'}${where}`,
        fatal: true,
      });
    };
    worker.onmessageerror = () => {
      this.onMessage({
        type: 'env/error',
        envId,
        during: 'receiving a message',
        message: 'a message from the environment worker could not be read',
        fatal: false,
      });
    };
    this.send({ type: 'env/init', init });
  }

  /** Sends a command (ignored once terminated). */
  send(msg: MainToEnv, transfer: Transferable[] = []): void {
    this.worker?.postMessage(msg, transfer);
  }

  /** Stops the worker and, with it, its helpers. */
  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
  }
}
