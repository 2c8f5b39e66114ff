package org.pddls.server.internal;

import jakarta.servlet.http.HttpServletRequest;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.SocketChannel;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.eclipse.jetty.ee10.servlet.ServletContextRequest;
import org.eclipse.jetty.io.EndPoint;

/**
 * Notices clients that closed their connection while their request waits for or holds a worker, so that
 * the request is cancelled and the worker freed. Jetty reports nothing to a suspended HTTP/1.1 request whose
 * client left: nobody reads the connection while the request is handled. So every {@link #sweep()} reads
 * each watched connection without blocking: end of stream (or a reset) means the client left; nothing
 * means it still waits. A byte read is a request the client pipelined behind this one, which cannot be
 * handed back to Jetty: the watch stops, and the answer closes the connection ({@code Connection: close}),
 * on which a pipelining client sends that request again (RFC 9112, 9.3.2).
 *
 * <p>Only plain-socket HTTP/1 connections are watched (the server's only connector); any other request
 * gets no watch and runs until its limit.
 */
final class Disconnects {

  /** One request's connection while it is watched. */
  static final class Watch {
    private final SocketChannel channel;
    private final Runnable onGone;
    private boolean stopped;
    private boolean pipelined;

    private Watch(SocketChannel channel, Runnable onGone) {
      this.channel = channel;
      this.onGone = onGone;
    }

    /**
     * Stops watching before the answer is written (a client that got its answer may send its next request
     * at once, which must be Jetty's to read); true when the answer must close the connection.
     */
    synchronized boolean stop() {
      stopped = true;
      return pipelined;
    }

    /** Reads the connection once; true when the watch is over. */
    private boolean check(ByteBuffer buffer) {
      boolean gone;
      synchronized (this) {
        if (stopped) {
          return true;
        }
        int n;
        try {
          buffer.clear();
          n = channel.read(buffer);
        } catch (IOException e) {
          n = -1;
        }
        if (n == 0) {
          return false;
        }
        stopped = true;
        pipelined = n > 0;
        gone = n < 0;
      }
      if (gone) {
        onGone.run();
      }
      return true;
    }
  }

  private final Set<Watch> watched = ConcurrentHashMap.newKeySet();
  private final ByteBuffer buffer = ByteBuffer.allocate(1);

  /**
   * Watches the request's connection; {@code onGone} runs (on the sweeping thread) once the client has
   * left. Null when the connection cannot be watched.
   */
  Watch watch(HttpServletRequest request, Runnable onGone) {
    SocketChannel channel = channel(request);
    if (channel == null) {
      return null;
    }
    Watch w = new Watch(channel, onGone);
    watched.add(w);
    return w;
  }

  /** Reads every watched connection once; run on one thread, every few hundred milliseconds. */
  void sweep() {
    watched.removeIf(w -> w.check(buffer));
  }

  int size() {
    return watched.size();
  }

  private static SocketChannel channel(HttpServletRequest request) {
    try {
      if (request.isSecure() || !request.getProtocol().startsWith("HTTP/1.")) {
        return null;
      }
      ServletContextRequest core = ServletContextRequest.getServletContextRequest(request);
      if (core == null) {
        return null;
      }
      EndPoint endPoint = core.getConnectionMetaData().getConnection().getEndPoint();
      return endPoint.getTransport() instanceof SocketChannel channel && !channel.isBlocking() ? channel : null;
    } catch (RuntimeException e) {
      return null;
    }
  }
}
