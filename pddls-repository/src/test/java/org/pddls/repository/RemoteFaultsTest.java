package org.pddls.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.time.Duration;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * An endpoint that is down, slow, refuses the credentials or fails: a {@link RepositoryException} with a
 * stable code within the timeouts, never a hang, and never the password in the message. The faulty endpoints
 * are real HTTP servers on loopback ports the OS picks.
 */
class RemoteFaultsTest {

  private HttpServer server;

  @AfterEach
  void stop() {
    if (server != null) {
      server.stop(0);
    }
  }

  private String serve(int status, long delayMillis) throws Exception {
    server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    server.createContext("/", exchange -> {
      try {
        Thread.sleep(delayMillis);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
      }
      byte[] body = ("status " + status).getBytes();
      if (status == 401) {
        exchange.getResponseHeaders().add("WWW-Authenticate", "Basic realm=\"skills\"");
      }
      exchange.sendResponseHeaders(status, body.length);
      exchange.getResponseBody().write(body);
      exchange.close();
    });
    server.setExecutor(java.util.concurrent.Executors.newCachedThreadPool());
    server.start();
    return "http://127.0.0.1:" + server.getAddress().getPort() + "/skills";
  }

  private static RepositoryException fails(RemoteEndpoint endpoint) {
    try (SkillRepository repo = SkillRepository.connect(endpoint)) {
      return assertThrows(RepositoryException.class, repo::domains);
    }
  }

  @Test
  void down() throws Exception {
    int port;
    try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
      port = s.getLocalPort();
    }
    RepositoryException e = fails(RemoteEndpoint.builder("http://127.0.0.1:" + port + "/skills")
        .connectTimeout(Duration.ofSeconds(2)).build());
    assertEquals("repo-unreachable", e.code(), e::getMessage);
  }

  @Test
  void slowAnswersEndInATimeout() throws Exception {
    String url = serve(200, 20_000);
    RepositoryException e = fails(RemoteEndpoint.builder(url)
        .connectTimeout(Duration.ofSeconds(1)).readTimeout(Duration.ofSeconds(1)).build());
    assertEquals("repo-timeout", e.code(), e::getMessage);
  }

  @Test
  void refusedCredentialsAreSaidWithoutThePassword() throws Exception {
    String url = serve(401, 0);
    RepositoryException e = fails(RemoteEndpoint.builder(url).credentials("robot", "s3cret-pass").build());
    assertEquals("repo-unauthorized", e.code(), e::getMessage);
    assertFalse(e.getMessage().contains("s3cret-pass"), e::getMessage);
    assertTrue(e.getMessage().contains(url), e::getMessage);
  }

  @Test
  void serverErrorsAreSaidWithTheStatus() throws Exception {
    String url = serve(503, 0);
    RepositoryException e = fails(RemoteEndpoint.builder(url).build());
    assertEquals("repo-endpoint-error", e.code(), e::getMessage);
    assertTrue(e.getMessage().contains("HTTP 503"), e::getMessage);
  }
}
