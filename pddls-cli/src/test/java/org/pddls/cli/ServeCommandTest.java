package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code pddls serve}'s refusals at start (the service itself is tested in pddls-server). */
class ServeCommandTest {

  @Test
  void refusesAnOpenAddressWithoutAToken() {
    CliRun r = CliRun.run("serve", "--bind", "0.0.0.0", "--port", "0");
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r.toString());
    assertTrue(r.err().contains("serve-open-bind") && r.err().contains("--token-file"), r.err());
    assertEquals("", r.out());
  }

  @Test
  void refusesAnEmptyTokenFile(@TempDir Path dir) throws Exception {
    Path token = Files.writeString(dir.resolve("token"), "\n");
    CliRun r = CliRun.run("serve", "--bind", "0.0.0.0", "--port", "0", "--token-file", token.toString());
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r.toString());
    assertTrue(r.err().contains("bad-token-file"), r.err());
  }

  @Test
  void refusesBadLimits() {
    CliRun r = CliRun.run("serve", "--port", "0", "--workers", "0");
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r.toString());
    assertTrue(r.err().contains("bad-workers"), r.err());
  }
}
