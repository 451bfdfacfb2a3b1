/**
 * The champion's network card: the diagram (redrawn only when the network
 * differs) and, while a replay plays, its node values at the frame the 3D
 * view shows. Draws 'network' and 'activations'.
 */
import { h, setChildren } from '../../ui/dom';
import { networkSignature, renderNetworkDiagram, setNodeActivations } from '../../ui/network-diagram';
import type { NetworkView } from '../../protocol/views';
import type { FarmContext } from './context';

export interface NetworkPanel {
  element: HTMLElement;
  /** The replay frame the 3D view shows now (the diagram's activations follow it). */
  showReplayFrame(frame: number): void;
}

const placeholder = (): HTMLElement =>
  h('p', { class: 'placeholder' }, 'The champion’s network appears after the first generation.');

export function networkPanel(ctx: FarmContext): NetworkPanel {
  const networkHost = h('div', { class: 'diagram diagram-farm', testid: 'farm-network' }, placeholder());
  const networkCaption = h('p', { class: 'caption', testid: 'farm-network-caption' });
  const element = h(
    'div',
    { class: 'card farm-network' },
    h('h2', {}, 'Champion network'),
    networkHost,
    h(
      'div',
      { class: 'legend' },
      h('span', { class: 'swatch swatch-pos' }),
      'positive',
      h('span', { class: 'swatch swatch-neg' }),
      'negative',
      h('span', { class: 'legend-note' }, 'width ∝ |weight| · node fill = activation in the replay'),
    ),
    networkCaption,
  );
  let networkSvg: SVGSVGElement | null = null;
  let shownNetwork: NetworkView | null = null;
  /** `networkSignature` of the diagram drawn: a new champion with the same network keeps the drawing. */
  let shownNetworkKey = '';
  let replayFrame = 0;

  ctx.draw.register('network', () => {
    const env = ctx.selected;
    const net = env?.snapshot.replay?.network ?? env?.snapshot.network ?? null;
    if (!net) {
      networkSvg = null;
      shownNetwork = null;
      shownNetworkKey = '';
      setChildren(networkHost, placeholder());
      networkCaption.textContent = '';
      return;
    }
    if (net === shownNetwork) return;
    shownNetwork = net;
    // Every generation brings a new object (in its report and in its replay);
    // rebuilding the SVG costs a frame, so only a network that differs is redrawn.
    const key = networkSignature(net);
    if (networkSvg && key === shownNetworkKey) return;
    shownNetworkKey = key;
    const columns = new Map<string, number>();
    for (const n of net.nodes) columns.set(n.kind, (columns.get(n.kind) ?? 0) + 1);
    const tallest = Math.max(
      columns.get('input') ?? 0,
      columns.get('output') ?? 0,
      (columns.get('hidden') ?? 0) / 2,
      4,
    );
    // Big networks (the spider bot has 96 outputs) get small nodes and a tall drawing, all of it in view.
    const radius = tallest > 60 ? 3 : tallest > 30 ? 4.5 : tallest > 14 ? 6.5 : 10;
    const height = Math.max(260, Math.min(1000, tallest * (2 * radius + 3) + 40));
    networkSvg = renderNetworkDiagram(net, { width: 560, height, nodeRadius: radius, labels: tallest <= 14 });
    setChildren(networkHost, networkSvg);
    const hidden = columns.get('hidden') ?? 0;
    const enabled = net.links.filter((l) => l.enabled).length;
    networkCaption.textContent = `${columns.get('input') ?? 0} inputs, ${hidden} hidden, ${columns.get('output') ?? 0} outputs; ${enabled} enabled links (of ${net.links.length}).`;
  });
  // Lights up the diagram with the replay's node values at the frame the 3D view shows.
  ctx.draw.register('activations', () => {
    const r = ctx.selected?.snapshot.replay;
    const frame = replayFrame;
    if (networkSvg && r && r.activationNodes.length > 0 && frame < r.frameCount)
      setNodeActivations(networkSvg, r.activationNodes, r.activations, frame * r.activationNodes.length);
  });
  ctx.signals.selectedEvent.add((what) => {
    if (what === 'ready' || what === 'generation' || what === 'replay') ctx.draw.invalidate('network');
  });
  ctx.signals.selection.add((why) => {
    if (why === 'select') shownNetwork = null;
  });

  return {
    element,
    showReplayFrame(frame) {
      replayFrame = frame;
      ctx.draw.invalidate('activations');
    },
  };
}
