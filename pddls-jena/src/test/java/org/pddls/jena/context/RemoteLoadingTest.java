package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import com.sun.net.httpserver.HttpsConfigurator;
import com.sun.net.httpserver.HttpsServer;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.time.Duration;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import javax.net.ssl.KeyManagerFactory;
import javax.net.ssl.SSLContext;
import javax.net.ssl.TrustManagerFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.riot.RiotException;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;

/** Remote contexts, against a loopback server on 127.0.0.1 and a random port. */
class RemoteLoadingTest {

  private static final String CONTEXT = "{\"@context\": {\"available\": \"http://example.org/r/available\"}}";

  private final Map<String, AtomicInteger> hits = new ConcurrentHashMap<>();
  /**
   * Holds the slow answers until the test is over (or 20 s, should a client wait for them by mistake): the
   * clients' short timeout never sees them.
   */
  private final CountDownLatch slowAnswer = new CountDownLatch(1);
  /** A thread per exchange: a held answer does not hold up the next request. */
  private final ExecutorService exchanges = Executors.newCachedThreadPool();
  private HttpServer server;

  @AfterEach
  void stop() {
    slowAnswer.countDown();
    if (server != null) {
      server.stop(0);
    }
    exchanges.shutdownNow();
  }

  @Test
  void nothingIsFetchedByDefault() throws IOException {
    String base = startHttp();
    ContextException e =
        assertThrows(ContextException.class, () -> resolve(ContextResolver.create(), base + "ctx.jsonld"));
    assertEquals("context-unavailable", e.errors().get(0).code());
    assertEquals(0, total(), "zero requests");
  }

  @Test
  void httpIsRefusedEvenWhenAllowed() throws IOException {
    String base = startHttp();
    ContextResolver r = ContextResolver.create(ContextSettings.builder().allowRemote(base).build());
    ContextException e = assertThrows(ContextException.class, () -> resolve(r, base + "ctx.jsonld"));
    assertTrue(e.getMessage().contains("https only"), e.getMessage());
    assertEquals(0, total());
  }

  @Test
  void jenasJsonLdReaderGetsTheGuardToo() throws IOException {
    String base = startHttp();
    String doc = "{\"@context\": \"" + base + "ctx.jsonld\", \"@id\": \"http://example.org/x\", \"available\": \"yes\"}";
    // Without the guard Jena fetches: this shows the server would see a request.
    RDFParser.fromString(doc, Lang.JSONLD).errorHandler(quietJena()).toGraph();
    assertEquals(1, total());
    assertThrows(
        RiotException.class,
        () ->
            RDFParser.fromString(doc, Lang.JSONLD)
                .context(ContextResolver.create().jenaContext())
                .errorHandler(quietJena())
                .toGraph());
    assertEquals(1, total(), "no request through the guarded reader");
  }

  /**
   * The answers that come are given a generous timeout (a first TLS handshake on a loaded machine), the ones
   * that never come in full a short one: no headers, or headers and then a body that trickles in.
   */
  @Test
  void httpsUnderAnAllowedPrefixLoadsButNeverFollowsRedirects(@TempDir Path dir) throws Exception {
    SSLContext ssl = selfSigned(dir);
    String base = startHttps(ssl);
    ContextSettings.Builder settings =
        ContextSettings.builder()
            .allowRemote(base)
            .sslContext(ssl)
            .timeout(Duration.ofSeconds(30))
            .maxDocumentBytes(4096);
    ContextResolver r = ContextResolver.create(settings.build());
    assertEquals(
        Optional.of("http://example.org/r/available"),
        resolve(r, base + "ctx.jsonld").iriOf(SymbolKind.PREDICATE, "available"));
    assertRefused(r, base + "redirect", "redirect refused");
    assertRefused(r, base + "big", "size cap");
    ContextResolver impatient = ContextResolver.create(settings.timeout(Duration.ofSeconds(1)).build());
    assertRefused(impatient, base + "slow", "fetching failed: no whole answer within the timeout of 1000 ms");
    assertRefused(impatient, base + "trickle", "fetching failed: no whole answer within the timeout of 1000 ms");
    assertEquals(1, hits.get("/ctx.jsonld").get(), "the redirect target was not fetched");
    assertRefused(ContextResolver.create(ContextSettings.builder().sslContext(ssl).build()), base + "ctx.jsonld",
        "remote loading is off");
    assertEquals(1, hits.get("/ctx.jsonld").get(), "not allowed: not fetched");
  }

  private void assertRefused(ContextResolver r, String iri, String why) {
    ContextException e = assertThrows(ContextException.class, () -> resolve(r, iri));
    assertTrue(e.getMessage().contains(why), e.getMessage());
  }

  private static LinkedNames resolve(ContextResolver r, String iri) {
    Domain d = Fixtures.demoDomain(Fixtures.context("<", iri));
    return r.resolve(d, ErrorHandler.silent());
  }

  private int total() {
    return hits.values().stream().mapToInt(AtomicInteger::get).sum();
  }

  private String startHttp() throws IOException {
    server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    routes();
    server.start();
    return "http://127.0.0.1:" + server.getAddress().getPort() + "/";
  }

  private String startHttps(SSLContext ssl) throws IOException {
    HttpsServer https = HttpsServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    https.setHttpsConfigurator(new HttpsConfigurator(ssl));
    server = https;
    routes();
    server.start();
    return "https://127.0.0.1:" + server.getAddress().getPort() + "/";
  }

  private void routes() {
    server.createContext("/", this::serve);
    server.setExecutor(exchanges);
  }

  private void serve(HttpExchange x) throws IOException {
    String path = x.getRequestURI().getPath();
    hits.computeIfAbsent(path, p -> new AtomicInteger()).incrementAndGet();
    switch (path) {
      case "/redirect" -> {
        x.getResponseHeaders().add("Location", "/ctx.jsonld");
        x.sendResponseHeaders(302, -1);
      }
      case "/big" -> send(x, "{\"@context\": {\"a\": \"" + "x".repeat(10_000) + "\"}}");
      case "/slow" -> {
        holdSlowAnswer();
        send(x, CONTEXT);
      }
      case "/trickle" -> trickle(x);
      default -> send(x, CONTEXT);
    }
    x.close();
  }

  private void holdSlowAnswer() {
    try {
      slowAnswer.await(20, TimeUnit.SECONDS);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }

  /** The headers and a first byte at once, the rest of the body only when the test is over. */
  private void trickle(HttpExchange x) throws IOException {
    byte[] bytes = CONTEXT.getBytes(StandardCharsets.UTF_8);
    x.getResponseHeaders().add("Content-Type", "application/ld+json");
    try {
      x.sendResponseHeaders(200, bytes.length);
      x.getResponseBody().write(bytes, 0, 1);
      x.getResponseBody().flush();
      holdSlowAnswer();
      x.getResponseBody().write(bytes, 1, bytes.length - 1);
    } catch (IOException e) {
      // the client gave up: nothing to do
    }
  }

  private static void send(HttpExchange x, String body) throws IOException {
    byte[] bytes = body.getBytes(StandardCharsets.UTF_8);
    x.getResponseHeaders().add("Content-Type", "application/ld+json");
    try {
      x.sendResponseHeaders(200, bytes.length);
      x.getResponseBody().write(bytes);
    } catch (IOException e) {
      // the client gave up (timeout, size cap): nothing to do
    }
  }

  private static org.apache.jena.riot.system.ErrorHandler quietJena() {
    return org.apache.jena.riot.system.ErrorHandlerFactory.errorHandlerStrictNoLogging;
  }

  /** A key pair for 127.0.0.1 made by the JDK's keytool; the same store is key and trust store. */
  private static SSLContext selfSigned(Path dir) throws Exception {
    Path store = dir.resolve("loopback.p12");
    Path keytool = Path.of(System.getProperty("java.home"), "bin", "keytool");
    Assumptions.assumeTrue(Files.isExecutable(keytool), "keytool not found in java.home");
    Process p =
        new ProcessBuilder(
                keytool.toString(), "-genkeypair", "-alias", "loopback", "-keyalg", "RSA", "-keysize", "2048",
                "-dname", "CN=127.0.0.1", "-ext", "san=ip:127.0.0.1", "-validity", "2", "-storetype",
                "PKCS12", "-keystore", store.toString(), "-storepass", "changeit", "-keypass", "changeit")
            .redirectErrorStream(true)
            .start();
    p.getInputStream().readAllBytes();
    Assumptions.assumeTrue(p.waitFor() == 0, "keytool failed");
    KeyStore ks = KeyStore.getInstance("PKCS12");
    try (InputStream in = new ByteArrayInputStream(Files.readAllBytes(store))) {
      ks.load(in, "changeit".toCharArray());
    }
    KeyManagerFactory kmf = KeyManagerFactory.getInstance(KeyManagerFactory.getDefaultAlgorithm());
    kmf.init(ks, "changeit".toCharArray());
    TrustManagerFactory tmf = TrustManagerFactory.getInstance(TrustManagerFactory.getDefaultAlgorithm());
    tmf.init(ks);
    SSLContext ssl = SSLContext.getInstance("TLS");
    ssl.init(kmf.getKeyManagers(), tmf.getTrustManagers(), null);
    return ssl;
  }
}
