package org.pddls.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** An embedded repository and other processes: a held folder is refused clearly; kill -9 mid-add is atomic. */
class EmbeddedProcessesTest {

  @TempDir Path work;

  private static Process child(String... args) throws Exception {
    String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
    List<String> command = new java.util.ArrayList<>(List.of(java, "-Xmx256m", "-cp",
        System.getProperty("java.class.path"), RepositoryChild.class.getName()));
    command.addAll(List.of(args));
    return new ProcessBuilder(command).redirectError(ProcessBuilder.Redirect.DISCARD).start();
  }

  private static void await(Process p, String line) throws Exception {
    BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8));
    for (String l = r.readLine(); l != null; l = r.readLine()) {
      if (l.equals(line)) {
        return;
      }
    }
    throw new AssertionError("the child process ended before saying " + line);
  }

  @Test
  void aFolderAnotherProcessHoldsIsRefusedNamingTheFolderAndTheHolder() throws Exception {
    Path folder = work.resolve("repo");
    Process holder = child("hold", folder.toString());
    try {
      await(holder, "ready");
      RepositoryException e = assertThrows(RepositoryException.class, () -> SkillRepository.open(folder));
      assertEquals("repo-locked", e.code());
      assertTrue(e.getMessage().contains(folder.toString()), e::getMessage);
      assertTrue(e.getMessage().contains("process " + holder.pid()), e::getMessage);
    } finally {
      holder.destroyForcibly().waitFor(30, TimeUnit.SECONDS);
    }
  }

  @Test
  void killMinus9DuringAnAddLeavesTheRepositoryAsBeforeOrAsAfter() throws Exception {
    Path folder = work.resolve("repo");
    Path files = work.resolve("domains");
    GeneratedDomains.write(files, 150, 10);
    try (SkillRepository repo = SkillRepository.open(folder)) {
      repo.add(List.of(Scenario.ARM), null, org.pddls.core.diag.ErrorHandler.silent());
    }
    Process adder = child("add", folder.toString(), files.toString());
    await(adder, "adding");
    // Killed while reading, converting or committing: whichever it is, the store is whole.
    Thread.sleep(1500);
    adder.destroyForcibly().waitFor(30, TimeUnit.SECONDS);
    try (SkillRepository repo = SkillRepository.open(folder)) {
      int domains = repo.domains().size();
      assertTrue(domains == 1 || domains == 151, "domains after the kill: " + domains);
      assertEquals(domains == 1 ? 2 : 1502, repo.skills(SkillFilter.ALL).size());
    }
  }
}
