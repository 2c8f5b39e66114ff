package org.pddls.maven;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.apache.maven.plugin.MojoFailureException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The goals' behaviour that the invoker projects do not vary: skipping, and a scenario without its inputs.
 * (The invoker runs in src/it build real projects with the packaged plugin.)
 */
class MojoUnitTest {

  @TempDir Path project;

  private void brokenDomain() throws Exception {
    Path dir = Files.createDirectories(project.resolve("src/main/pddls"));
    Files.writeString(dir.resolve("domain.pddls"), "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x)\n"
        + "  :precondition (q ?x) :effect (p ?x)))\n");
  }

  private CheckMojo check(boolean skip) {
    CheckMojo mojo = new CheckMojo();
    mojo.basedir = project.toFile();
    mojo.buildDirectory = new File(project.toFile(), "target");
    mojo.skip = skip;
    return mojo;
  }

  @Test
  void checkFailsOnAnErrorAndIsSkippedWhenAsked() throws Exception {
    brokenDomain();
    MojoFailureException e = assertThrows(MojoFailureException.class, () -> check(false).execute());
    assertTrue(e.getMessage().contains("1 error"), e.getMessage());
    assertDoesNotThrow(() -> check(true).execute(), "<skip> / -Dpddls.skip");
  }

  @Test
  void aScenarioWithoutItsProblemFailsNamingIt() {
    PlanMojo mojo = new PlanMojo();
    mojo.basedir = project.toFile();
    mojo.buildDirectory = new File(project.toFile(), "target");
    mojo.planTimeout = 10;
    mojo.scenarios = List.of(new Scenario());
    MojoFailureException e = assertThrows(MojoFailureException.class, mojo::execute);
    assertTrue(e.getMessage().startsWith("scenario scenario: expected solvable, but the inputs have errors"),
        e.getMessage());
    mojo.skip = true;
    assertDoesNotThrow(mojo::execute);
  }
}
