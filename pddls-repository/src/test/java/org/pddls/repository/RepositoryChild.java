package org.pddls.repository;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.pddls.core.diag.ErrorHandler;

/**
 * A second process for the tests: {@code hold DIR} opens a repository and keeps it open; {@code add DIR FOLDER}
 * adds every file of FOLDER in one transaction. Each says where it is on stdout, one line at a time.
 */
public final class RepositoryChild {

  private RepositoryChild() {}

  public static void main(String[] args) throws Exception {
    try (SkillRepository repo = SkillRepository.open(Path.of(args[1]))) {
      if (args[0].equals("hold")) {
        System.out.println("ready");
        System.out.flush();
        Thread.sleep(120_000);
        return;
      }
      List<Path> files;
      try (Stream<Path> s = Files.list(Path.of(args[2]))) {
        files = s.sorted().toList();
      }
      System.out.println("adding");
      System.out.flush();
      repo.add(files, null, ErrorHandler.silent());
      System.out.println("added");
      System.out.flush();
    }
  }
}
