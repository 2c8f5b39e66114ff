package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Map;
import org.junit.jupiter.api.Test;

/**
 * A bounded load (it stops by itself): 200 {@code /plan} requests from 8 clients mixing the paper's pegs and
 * holes under three contradictory scenes and the stacking example; every answer must be the right one. The
 * full 2,000 requests from 32 clients, with figures, is {@code org.pddls.bench.service.ServiceBenchmark},
 * on the same {@link LoadRun}.
 */
class LoadTest {

  static final int REQUESTS = 200;
  static final int CLIENTS = 8;

  @Test
  void everyAnswerUnderLoadIsTheRightOne() throws Exception {
    try (PlanningServer server = PlanningServer.start(ServerSettings.builder().port(0).workers(2).maxQueue(256)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).knowledge(Scenes.ontology("stacking.ttl")).build())) {
      LoadRun.Result result = LoadRun.run(server.uri(), "/plan", Scenes.mixedLoad(), REQUESTS, CLIENTS, null);
      assertEquals(0, result.errors(), "requests that failed");
      assertEquals(Map.of(), result.wrong());
    }
  }
}
