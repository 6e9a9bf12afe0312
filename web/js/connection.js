// The one WebSocket to the server (docs/protocol.md), kept open: when it closes — the server
// restarted, the network hiccupped — it reconnects with an exponential backoff (0.25 s doubling
// to 4 s), so a page left open picks the stream up again by itself.

export const PROTOCOL_VERSION = 1;

export class Connection {
  // onMessage(msg) for every parsed server message; onState(connected, detail) on changes
  constructor({ onMessage, onStatus, path = '/ws' }) {
    this.onMessage = onMessage;
    this.onStatus = onStatus || (() => {});
    this.url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}${path}`;
    this.backoffMs = 250;
    this.socket = null;
    this.connects = 0;
    this.open();
  }

  open() {
    const ws = new WebSocket(this.url);
    this.socket = ws;
    ws.onopen = () => {
      this.backoffMs = 250;
      this.connects += 1;
      this.onStatus(true, this.connects > 1 ? 'reconnected' : 'connected');
    };
    ws.onmessage = (event) => {
      let msg;
      try {
        msg = JSON.parse(event.data);
      } catch {
        return;  // the server sends JSON only; anything else is not ours to show
      }
      this.onMessage(msg);
    };
    ws.onclose = () => {
      if (this.socket !== ws) return;
      this.socket = null;
      const wait = this.backoffMs;
      this.backoffMs = Math.min(4000, this.backoffMs * 2);
      this.onStatus(false, `disconnected, retrying in ${(wait / 1000).toFixed(2)} s`);
      setTimeout(() => this.open(), wait);
    };
    // an error is always followed by close, which retries
    ws.onerror = () => {};
  }

  get connected() {
    return this.socket !== null && this.socket.readyState === WebSocket.OPEN;
  }

  // sends one message object; false when not connected (the caller may retry later)
  send(message) {
    if (!this.connected) return false;
    this.socket.send(JSON.stringify({ version: PROTOCOL_VERSION, ...message }));
    return true;
  }

  control(command, fields = {}) {
    return this.send({ type: 'control', command, ...fields });
  }
}
