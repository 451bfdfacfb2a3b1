/**
 * A minimal signal: panels subscribe to what happens on the page (an
 * environment's event, a new selection) instead of calling each other.
 */
export class Signal<T> {
  private readonly listeners: Array<(value: T) => void> = [];

  /** Calls `listener` on every dispatch, in the order of subscription. */
  add(listener: (value: T) => void): void {
    this.listeners.push(listener);
  }

  dispatch(value: T): void {
    for (const l of this.listeners) l(value);
  }
}
