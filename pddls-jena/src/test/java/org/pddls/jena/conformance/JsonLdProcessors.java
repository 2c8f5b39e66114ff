package org.pddls.jena.conformance;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.riot.RiotException;
import org.apache.jena.riot.lang.LangJSONLD11;
import org.apache.jena.sparql.util.Context;

/**
 * The JSON-LD processors a document is read by in the conformance tests: Titanium (through Jena, with a
 * document loader that refuses everything), pyld and rdflib (one Python process for all files), and
 * jsonld.js (one Node process). Each reads a batch of files and gives each file's graph, or the reason it
 * could not; a processor that is not installed is absent with the reason why.
 *
 * <p>jsonld.js is looked for in the system property {@code pddls.jsonldjs} (a folder holding
 * {@code node_modules/jsonld}), the environment variable {@code PDDLS_JSONLD_JS}, then
 * {@code ~/.cache/pddls/jsonld-js} and {@code target/jsonld-js} ({@code npm install jsonld --prefix DIR}).
 */
public final class JsonLdProcessors {
  private JsonLdProcessors() {}

  /**
   * A processor's graph of each input file it read (read when asked, so that a batch of large documents
   * is not held in memory at once), and the message of each file it could not read.
   */
  public record Outcome(String processor, Map<Path, java.util.function.Supplier<Model>> graphs,
      Map<Path, String> errors) {}

  /**
   * The processors by name, each with its outcome for the files, or absent with why in {@code skipped}. The
   * external processors run at the same time as each other and as Titanium.
   */
  public static Map<String, Outcome> readAll(List<Path> files, Path workDir, Map<String, String> skipped) {
    Map<String, List<String>> commands = new LinkedHashMap<>();
    for (String python : List.of("pyld", "rdflib")) {
      commands.put(python, pythonCommand(python, workDir));
    }
    Path module = jsonldJs();
    if (module == null) {
      skipped.put("jsonld-js", "jsonld.js not found (npm install jsonld --prefix ~/.cache/pddls/jsonld-js)");
    } else {
      commands.put("jsonld-js", nodeCommand(module, workDir));
    }
    Map<String, Process> running = new LinkedHashMap<>();
    commands.forEach((name, command) -> {
      Process p = start(name, command, files, workDir, skipped);
      if (p != null) {
        running.put(name, p);
      }
    });
    Map<String, Outcome> out = new LinkedHashMap<>();
    out.put("titanium", titanium(files));
    running.forEach((name, p) -> {
      Outcome o = collect(name, p, files, workDir, skipped);
      if (o != null) {
        out.put(name, o);
      }
    });
    return out;
  }

  private static Outcome titanium(List<Path> files) {
    Map<Path, java.util.function.Supplier<Model>> graphs = new LinkedHashMap<>();
    Map<Path, String> errors = new LinkedHashMap<>();
    for (Path f : files) {
      Model m = ModelFactory.createDefaultModel();
      try {
        Context context = new Context();
        context.set(LangJSONLD11.JSONLD_OPTIONS, new com.apicatalog.jsonld.JsonLdOptions((url, options) -> {
          throw new com.apicatalog.jsonld.JsonLdError(com.apicatalog.jsonld.JsonLdErrorCode.LOADING_DOCUMENT_FAILED,
              "refused to load " + url);
        }));
        RDFParser.create().source(f).lang(Lang.JSONLD11).base("urn:pddls:base/").context(context).parse(m);
        Path nt = f.resolveSibling(f.getFileName() + ".titanium.nt");
        try (java.io.OutputStream out = Files.newOutputStream(nt)) {
          org.apache.jena.riot.RDFDataMgr.write(out, m, Lang.NTRIPLES);
        }
        graphs.put(f, () -> ntriples(nt));
      } catch (RiotException e) {
        errors.put(f, e.getMessage());
      } catch (IOException e) {
        throw new UncheckedIOException(e);
      }
    }
    return new Outcome("titanium", graphs, errors);
  }

  private static List<String> pythonCommand(String processor, Path workDir) {
    Path script = resource("jsonld_to_ntriples.py", workDir);
    return List.of("python3", script.toString(), processor);
  }

  private static List<String> nodeCommand(Path module, Path workDir) {
    Path script = resource("jsonld_to_ntriples.js", workDir);
    return List.of("node", script.toString(), module.resolve("node_modules").resolve("jsonld").toString());
  }

  /** Starts one batch; null (with the reason in skipped) when the processor cannot be run. */
  private static Process start(String name, List<String> command, List<Path> files, Path workDir,
      Map<String, String> skipped) {
    try {
      Path listing = workDir.resolve(name + "-inputs.txt");
      List<String> lines = new ArrayList<>();
      files.forEach(f -> lines.add(f.toAbsolutePath().toString()));
      Files.write(listing, lines, StandardCharsets.UTF_8);
      List<String> full = new ArrayList<>(command);
      full.add(listing.toString());
      try {
        return new ProcessBuilder(full).redirectErrorStream(true)
            .redirectOutput(workDir.resolve(name + ".log").toFile()).start();
      } catch (IOException e) {
        skipped.put(name, "cannot run " + full.get(0) + ": " + e.getMessage());
        return null;
      }
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** Waits for a batch and reads its graphs; null (with the reason in skipped) when it did not run. */
  private static Outcome collect(String name, Process p, List<Path> files, Path workDir, Map<String, String> skipped) {
    try {
      if (!p.waitFor(10, TimeUnit.MINUTES)) {
        p.destroyForcibly();
        skipped.put(name, "did not finish");
        return null;
      }
      if (p.exitValue() != 0) {
        skipped.put(name, "exit " + p.exitValue() + ": " + Files.readString(workDir.resolve(name + ".log")).strip());
        return null;
      }
      Map<Path, java.util.function.Supplier<Model>> graphs = new LinkedHashMap<>();
      Map<Path, String> errors = new LinkedHashMap<>();
      for (Path f : files) {
        Path nt = f.resolveSibling(f.getFileName() + "." + name + ".nt");
        Path err = f.resolveSibling(f.getFileName() + "." + name + ".err");
        if (Files.exists(nt)) {
          graphs.put(f, () -> ntriples(nt));
        } else {
          errors.put(f, Files.exists(err) ? Files.readString(err).strip() : "no output");
        }
      }
      return new Outcome(name, graphs, errors);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IllegalStateException(e);
    }
  }

  /** An N-Triples file as a model. */
  public static Model ntriples(Path file) {
    Model m = ModelFactory.createDefaultModel();
    RDFParser.create().source(file).lang(Lang.NTRIPLES).parse(m);
    return m;
  }

  private static Path jsonldJs() {
    List<Path> candidates = new ArrayList<>();
    String property = System.getProperty("pddls.jsonldjs");
    if (property != null && !property.isBlank()) {
      candidates.add(Path.of(property));
    }
    String env = System.getenv("PDDLS_JSONLD_JS");
    if (env != null && !env.isBlank()) {
      candidates.add(Path.of(env));
    }
    candidates.add(Path.of(System.getProperty("user.home"), ".cache", "pddls", "jsonld-js"));
    candidates.add(Path.of("target", "jsonld-js"));
    for (Path c : candidates) {
      if (Files.isRegularFile(c.resolve("node_modules").resolve("jsonld").resolve("package.json"))) {
        return c.toAbsolutePath();
      }
    }
    return null;
  }

  private static Path resource(String name, Path workDir) {
    Path target = workDir.resolve(name);
    try (InputStream in = JsonLdProcessors.class.getResourceAsStream(name)) {
      if (in == null) {
        throw new IllegalStateException("missing test resource " + name);
      }
      Files.copy(in, target, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
      return target;
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
