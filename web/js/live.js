// The WebSocket streams (docs/api.md): one connection, topics subscribed by name, messages
// handed to the topic's listener. Reconnects after a drop and subscribes again; the server
// replays each topic's history, so nothing is missed.
import { withToken } from './api.js';

export class Live {
  constructor(port) {
    this.port = port;
    this.listeners = new Map();
    this.onstatus = () => {};
    this.connect();
  }

  connect() {
    this.socket = new WebSocket(withToken(`ws://${location.hostname}:${this.port}/`));
    this.socket.onopen = () => {
      this.onstatus('live');
      for (const topic of this.listeners.keys()) this.send({ type: 'subscribe', topic });
    };
    this.socket.onmessage = (event) => {
      const message = JSON.parse(event.data);
      this.listeners.get(message.topic)?.(message);
    };
    this.socket.onclose = () => {
      this.onstatus('offline');
      setTimeout(() => this.connect(), 1000);
    };
  }

  send(message) {
    if (this.socket.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify(message));
  }

  subscribe(topic, listener) {
    this.listeners.set(topic, listener);
    this.send({ type: 'subscribe', topic });
  }

  unsubscribe(topic) {
    if (!this.listeners.delete(topic)) return;
    this.send({ type: 'unsubscribe', topic });
  }
}
