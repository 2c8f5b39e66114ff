package org.pddls.jena.context.internal;

import java.io.IOException;
import java.io.InputStream;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import javax.net.ssl.SSLContext;

/**
 * One https GET: no redirects, a timeout, a size cap. Anything else is for the caller to refuse first. The
 * client is built on the first request: building one sets up TLS (about 0.5 s of a cold start), and most
 * runs never fetch anything (remote contexts are denied by default). The timeout bounds the whole answer:
 * the JDK's request timeout ends when the headers arrive, so a body that trickles in (a byte now and then,
 * under the size cap) is cut off at the same deadline.
 */
final class HttpsFetcher {

  private final Duration timeout;
  private final long maxBytes;
  private final SSLContext ssl;
  private HttpClient client;

  HttpsFetcher(Duration timeout, long maxBytes, SSLContext ssl) {
    this.timeout = timeout;
    this.maxBytes = maxBytes;
    this.ssl = ssl;
  }

  private synchronized HttpClient client() {
    if (client == null) {
      HttpClient.Builder b =
          HttpClient.newBuilder().followRedirects(HttpClient.Redirect.NEVER).connectTimeout(timeout);
      if (ssl != null) {
        b.sslContext(ssl);
      }
      client = b.build();
    }
    return client;
  }

  /** The body of a 200 response, whole within the timeout. */
  byte[] get(URI uri) throws IOException {
    long deadline = System.nanoTime() + timeout.toNanos();
    HttpRequest request =
        HttpRequest.newBuilder(uri)
            .timeout(timeout)
            .header("Accept", "application/ld+json, application/json;q=0.9")
            .GET()
            .build();
    HttpResponse<InputStream> response;
    try {
      response = client().send(request, HttpResponse.BodyHandlers.ofInputStream());
    } catch (HttpTimeoutException e) {
      throw late(e);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IOException("interrupted", e);
    }
    try (InputStream in = response.body()) {
      int status = response.statusCode();
      if (status >= 300 && status < 400) {
        throw new IOException(
            "redirect refused (HTTP " + status + " to "
                + response.headers().firstValue("Location").orElse("?") + ")");
      }
      if (status != 200) {
        throw new IOException("HTTP status " + status);
      }
      return readBy(in, deadline);
    }
  }

  /** The body up to the size cap; the stream is closed under the reader at the deadline. */
  private byte[] readBy(InputStream in, long deadline) throws IOException {
    AtomicBoolean ended = new AtomicBoolean();
    CompletableFuture.runAsync(() -> {
      if (ended.compareAndSet(false, true)) {
        try {
          in.close();
        } catch (IOException e) {
          // the reader fails on the closed stream all the same
        }
      }
    }, CompletableFuture.delayedExecutor(Math.max(0, deadline - System.nanoTime()), TimeUnit.NANOSECONDS));
    try {
      byte[] body = Bounded.read(in, maxBytes);
      ended.set(true);
      return body;
    } catch (IOException e) {
      if (!ended.compareAndSet(false, true)) {
        throw late(e);
      }
      throw e;
    }
  }

  private IOException late(IOException cause) {
    return new IOException("no whole answer within the timeout of " + timeout.toMillis() + " ms", cause);
  }
}
