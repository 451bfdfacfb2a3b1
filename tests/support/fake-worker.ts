/**
 * A stand-in for a `Worker` in the unit tests: it records what it is sent,
 * whether it was terminated, and lets the test deliver its messages
 * (`reply`) and its failure (`onerror`).
 */
export class FakeWorker<Sent = unknown> {
  readonly sent: Sent[] = [];
  terminated = false;
  onmessage: ((e: MessageEvent<unknown>) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;

  postMessage(msg: Sent): void {
    this.sent.push(msg);
  }

  terminate(): void {
    this.terminated = true;
  }

  /** Delivers `data` as a message from the worker. */
  reply(data: unknown): void {
    this.onmessage?.({ data } as MessageEvent<unknown>);
  }
}
