package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import jakarta.json.Json;
import jakarta.json.JsonObject;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.repository.SkillRepository;

/**
 * A request without domains is a plan query over the server's skill repository: the problem names the peg
 * tool's domain alone, and the arm's and the mobile base's skills join it because its goal needs them.
 */
class RepositoryPlanTest {

  @Test
  void aProblemAloneIsPlannedWithTheSkillsTheRepositorySelects(@TempDir Path dir) throws Exception {
    Path scenario = Scenes.fixtures().resolve("scenarios/skill-repository");
    try (SkillRepository repository = SkillRepository.open(dir.resolve("repo"))) {
      repository.add(List.of(scenario.resolve("arm-domain.pddls"), scenario.resolve("peg-tool-domain.pddls"),
          scenario.resolve("mobile-base-domain.pddls"), scenario.resolve("painter-domain.pddls"),
          scenario.resolve("alignment.ttl")), null, ErrorHandler.silent());
      RepositorySkills skills = new RepositorySkills(repository);
      ServerSettings settings = ServerSettings.builder().port(0).workers(1).build();
      try (PlanningServer server = PlanningServer.start(settings, Optional.of(skills))) {
        Client client = new Client(server.uri());
        JsonObject body = Json.createObjectBuilder()
            .add("problem", Scenes.scenario("skill-repository", "problem.pddls")).build();
        Client.Reply r = client.post("/plan", body);
        assertEquals(200, r.code(), r.body());
        JsonObject answer = r.json();
        assertEquals("solved", answer.getString("status"), r.body());
        String steps = answer.getJsonObject("plan").getJsonArray("steps").toString();
        assertTrue(steps.contains("pick") && steps.contains("drive") && steps.contains("insert-peg"), steps);
        assertFalse(steps.contains("paint"), steps);
        assertEquals(3, answer.getJsonObject("plan").getJsonArray("steps").size(), steps);
      }
    }
  }
}
