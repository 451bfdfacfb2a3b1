/**
 * The request/response half of talking to a worker, written once for every
 * client (the environment's Share, Export and run-file requests, the 3D
 * view's probes, the evaluator checker, the play page's worker, the
 * importer): each request gets a fresh id, waits in one pending map until
 * the reply with its id comes back, and is rejected when the reply is an
 * error, when the worker stops, crashes or is disposed (`rejectAll`), or,
 * if asked, when it takes too long. A reply for an id nobody waits for (a
 * late answer after a restart, a forged one) changes nothing. The messages
 * themselves, and their guards, stay in this folder's protocol modules.
 */

/** How one request ends: the answer picked from the reply, or the reason it failed. */
interface Waiter<Answer> {
  resolve(answer: Answer): void;
  reject(err: Error): void;
  timer: ReturnType<typeof setTimeout> | null;
}

export interface RequestOptions {
  /** Reject with "… took longer than N ms" after this long (none: wait for the reply or `rejectAll`). */
  timeoutMs?: number;
  /** What the request is, for the timeout's message. */
  what?: string;
}

/** The requests one client has in flight to its worker; `Answer`: what a reply carries. */
export class PendingRequests<Answer> {
  private nextId = 1;
  private readonly waiting = new Map<number, Waiter<Answer>>();

  /**
   * Sends a request: `send(id)` posts the message carrying `id`. The promise
   * settles with the reply's answer passed through `pick`, which returns
   * undefined for an answer of the wrong kind (the request fails with
   * "unexpected answer"). If `send` throws, the request fails with that.
   */
  request<T>(
    send: (id: number) => void,
    pick: (answer: Answer) => T | undefined,
    options: RequestOptions = {},
  ): Promise<T> {
    const id = this.nextId++;
    return new Promise<T>((resolve, reject) => {
      const waiter: Waiter<Answer> = {
        resolve: (answer) => {
          const picked = pick(answer);
          if (picked === undefined) reject(new Error(`unexpected answer to ${options.what ?? 'a request'}`));
          else resolve(picked);
        },
        reject,
        timer: null,
      };
      if (options.timeoutMs !== undefined) {
        const ms = options.timeoutMs;
        waiter.timer = setTimeout(
          () => this.reject(id, new Error(`${options.what ?? 'the request'} took longer than ${ms} ms`)),
          ms,
        );
      }
      this.waiting.set(id, waiter);
      try {
        send(id);
      } catch (err) {
        this.reject(id, err instanceof Error ? err : new Error(String(err)));
      }
    });
  }

  /** Answers request `id`; false (and nothing happens) when no request has that id. */
  resolve(id: number, answer: Answer): boolean {
    const w = this.take(id);
    w?.resolve(answer);
    return w !== undefined;
  }

  /** Fails request `id` (an error reply); false when no request has that id. */
  reject(id: number, err: Error): boolean {
    const w = this.take(id);
    w?.reject(err);
    return w !== undefined;
  }

  /** Fails every request in flight (the worker stopped, crashed or was disposed). */
  rejectAll(err: Error): void {
    const all = [...this.waiting.values()];
    for (const w of all) if (w.timer !== null) clearTimeout(w.timer);
    this.waiting.clear();
    for (const w of all) w.reject(err);
  }

  /** Requests waiting for their reply. */
  get size(): number {
    return this.waiting.size;
  }

  private take(id: number): Waiter<Answer> | undefined {
    const w = this.waiting.get(id);
    if (!w) return undefined;
    this.waiting.delete(id);
    if (w.timer !== null) clearTimeout(w.timer);
    return w;
  }
}

/** `pick` for requests whose every answer is the one wanted. */
export const anyAnswer = <T>(answer: T): T => answer;
