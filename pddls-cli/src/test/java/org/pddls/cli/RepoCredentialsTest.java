package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.apache.jena.fuseki.main.FusekiServer;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.tdb2.DatabaseMgr;
import org.apache.jena.tdb2.sys.TDBInternal;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Credentials for a repository endpoint, against a real Fuseki that demands HTTP basic authentication
 * (in-process, 127.0.0.1, a port the OS picks, over TDB2): from {@code PDDLS_REPO_USER} /
 * {@code PDDLS_REPO_PASSWORD} and from {@code --credentials FILE} the commands work; wrong or missing ones
 * are {@code [repo-unauthorized]}, exit 2; and the password is in no output, neither on success nor on
 * failure.
 */
class RepoCredentialsTest {

  private static final String USER = "vendor-bot";
  private static final String PASSWORD = "s3cret-Pa55word-9731";

  private static FusekiServer server;
  private static DatasetGraph dataset;
  private static Path folder;
  private static String url;

  @TempDir Path work;

  @BeforeAll
  static void startServer() throws Exception {
    folder = Files.createTempDirectory("pddls-fuseki-auth-");
    Path passwords = folder.resolve("passwd");
    Files.writeString(passwords, USER + ": " + PASSWORD + "\n");
    dataset = DatabaseMgr.connectDatasetGraph(folder.resolve("tdb2").toString());
    server = FusekiServer.create().loopback(true).port(0).passwordFile(passwords.toString())
        .add("/skills", dataset).build().start();
    url = "http://127.0.0.1:" + server.getHttpPort() + "/skills";
  }

  @AfterAll
  static void stopServer() throws Exception {
    server.stop();
    TDBInternal.expel(dataset);
    try (var files = Files.walk(folder)) {
      files.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
    }
  }

  @AfterEach
  void restoreEnvironment() {
    RepositoryOptions.environment = System.getenv();
  }

  private static String file(String name) {
    return Fixtures.path("skill-repository", name);
  }

  private static void assertNoPassword(CliRun run) {
    assertFalse(run.out().contains(PASSWORD) || run.err().contains(PASSWORD), "the password is printed: " + run);
  }

  @Test
  void credentialsFromTheEnvironmentAreAccepted() {
    RepositoryOptions.environment = Map.of("PDDLS_REPO_USER", USER, "PDDLS_REPO_PASSWORD", PASSWORD);
    CliRun add = CliRun.run("repo", "add", "--repo", url, file("arm-domain.pddls"), file("peg-tool-domain.pddls"));
    assertEquals(0, add.exitCode(), add::toString);
    assertNoPassword(add);
    CliRun list = CliRun.run("repo", "list", "--repo", url);
    assertEquals(0, list.exitCode(), list::toString);
    assertTrue(list.out().contains("http://arm-co.example/skills#pick"), list::toString);
    assertNoPassword(list);
  }

  @Test
  void credentialsFromAFileAreAccepted() throws Exception {
    Path credentials = work.resolve("repo.properties");
    Files.writeString(credentials, "user=" + USER + "\npassword=" + PASSWORD + "\n");
    CliRun query = CliRun.run("repo", "query", "--repo", url, "--credentials", credentials.toString(), "ASK {}");
    assertEquals(0, query.exitCode(), query::toString);
    assertNoPassword(query);
  }

  @Test
  void aWrongPasswordIsUnauthorizedAndNotPrinted() {
    String wrong = "not-the-Pa55word-4410";
    RepositoryOptions.environment = Map.of("PDDLS_REPO_USER", USER, "PDDLS_REPO_PASSWORD", wrong);
    for (String[] args : new String[][] {{"repo", "list", "--repo", url}, {"repo", "list", "--repo", url, "--debug"},
        {"repo", "add", "--repo", url, file("arm-domain.pddls")}}) {
      CliRun run = CliRun.run(args);
      assertEquals(2, run.exitCode(), run::toString);
      assertTrue(run.err().contains("[repo-unauthorized]"), run::toString);
      assertFalse(run.out().contains(wrong) || run.err().contains(wrong), "the password is printed: " + run);
      assertNoPassword(run);
    }
  }

  @Test
  void noCredentialsAreUnauthorized() {
    RepositoryOptions.environment = Map.of();
    CliRun run = CliRun.run("repo", "list", "--repo", url);
    assertEquals(2, run.exitCode(), run::toString);
    assertTrue(run.err().contains("[repo-unauthorized]"), run::toString);
  }
}
