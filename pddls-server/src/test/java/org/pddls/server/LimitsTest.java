package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.InputException;

/** The queue bound, the bearer token and the refusal of open addresses. */
class LimitsTest {

  @Test
  void aFullQueueAnswers503WithRetryAfter() {
    try (PlanningServer server = PlanningServer.start(ServerSettings.builder().port(0).workers(1).maxQueue(1)
        .build())) {
      HttpClient http = HttpClient.newHttpClient();
      List<CompletableFuture<HttpResponse<String>>> replies = new ArrayList<>();
      for (int i = 0; i < 4; i++) {
        replies.add(http.sendAsync(HttpRequest.newBuilder(server.uri().resolve("/plan"))
            .header("Content-Type", "application/json")
            .POST(HttpRequest.BodyPublishers.ofString(Scenes.pigeonhole(14, 2).toString())).build(),
            HttpResponse.BodyHandlers.ofString()));
      }
      List<HttpResponse<String>> busy = replies.stream().map(CompletableFuture::join)
          .filter(r -> r.statusCode() == 503).toList();
      assertTrue(!busy.isEmpty(), "no request was refused");
      assertEquals("1", busy.get(0).headers().firstValue("Retry-After").orElse(""));
    }
  }

  @Test
  void writesNeedTheBearerToken() {
    try (PlanningServer server = PlanningServer.start(ServerSettings.builder().port(0).workers(1)
        .token("s3cret").build())) {
      Client client = new Client(server.uri());
      Client.Reply denied = client.post("/plan", Scenes.pigeonhole(3, 5));
      assertEquals(401, denied.code());
      assertEquals(401, client.post("/plan", Scenes.pigeonhole(3, 5), "Authorization", "Bearer s3cres").code());
      Client.Reply ok = client.post("/plan", Scenes.pigeonhole(3, 5), "Authorization", "Bearer s3cret");
      assertEquals(200, ok.code(), ok.body());
      assertEquals("unsolvable", ok.json().getString("status"), ok.body());
      assertEquals(200, client.get("/health").code());
    }
  }

  @Test
  void refusesAnOpenAddressWithoutAToken() {
    InputException e = assertThrows(InputException.class,
        () -> PlanningServer.start(ServerSettings.builder().bind("0.0.0.0").port(0).build()));
    assertEquals("serve-open-bind", e.diagnostics().get(0).code());
  }
}
