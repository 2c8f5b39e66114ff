package org.pddls.jena.context.internal;

import java.io.IOException;
import java.io.InputStream;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import javax.net.ssl.SSLContext;

/** One https GET: no redirects, a timeout, a size cap. Anything else is for the caller to refuse first. */
final class HttpsFetcher {

  private final HttpClient client;
  private final Duration timeout;
  private final long maxBytes;

  HttpsFetcher(Duration timeout, long maxBytes, SSLContext ssl) {
    HttpClient.Builder b =
        HttpClient.newBuilder().followRedirects(HttpClient.Redirect.NEVER).connectTimeout(timeout);
    if (ssl != null) {
      b.sslContext(ssl);
    }
    this.client = b.build();
    this.timeout = timeout;
    this.maxBytes = maxBytes;
  }

  /** The body of a 200 response. */
  byte[] get(URI uri) throws IOException {
    HttpRequest request =
        HttpRequest.newBuilder(uri)
            .timeout(timeout)
            .header("Accept", "application/ld+json, application/json;q=0.9")
            .GET()
            .build();
    HttpResponse<InputStream> response;
    try {
      response = client.send(request, HttpResponse.BodyHandlers.ofInputStream());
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
      return Bounded.read(in, maxBytes);
    }
  }
}
