package org.pddls.cli.build;

import java.io.IOException;
import java.net.URI;
import java.nio.file.FileSystem;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.objectweb.asm.ClassReader;
import org.objectweb.asm.ClassVisitor;
import org.objectweb.asm.ClassWriter;
import org.objectweb.asm.Opcodes;

/**
 * A build step of the fat jar, not part of the product: rewrites the class files under the given folders of
 * a jar that are older than Java 6 (major version below 50) as Java 8 class files, the same code with stack
 * map frames computed. JDK 25's AOT cache leaves such old class files out (they need the old type-inferring
 * verifier), so picocli's, which every command loads first, were read and verified from the jar on every
 * start. A class whose code cannot be given frames (the old {@code jsr}/{@code ret} subroutines) is kept
 * as it was.
 *
 * <p>{@code ClassFileUpgrade JAR PREFIX...}: the jar is changed in place; says on stderr how many class
 * files it had to leave as they were, if any.
 */
public final class ClassFileUpgrade {

  /** Java 6's class file major version: from here on a class file may carry its own stack map frames. */
  private static final int FIRST_WITH_FRAMES = 50;

  private ClassFileUpgrade() {}

  public static void main(String[] args) throws IOException {
    if (args.length < 2) {
      System.err.println("usage: ClassFileUpgrade JAR PREFIX...");
      System.exit(2);
    }
    Path jar = Path.of(args[0]);
    int[] counts = new int[2];
    try (FileSystem zip = FileSystems.newFileSystem(URI.create("jar:" + jar.toUri()), Map.of())) {
      for (String prefix : List.of(args).subList(1, args.length)) {
        Path folder = zip.getPath(prefix);
        if (!Files.isDirectory(folder)) {
          continue;
        }
        try (Stream<Path> files = Files.walk(folder)) {
          for (Path file : files.filter(f -> f.toString().endsWith(".class")).toList()) {
            byte[] upgraded = upgrade(Files.readAllBytes(file));
            if (upgraded != null) {
              Files.write(file, upgraded);
              counts[0]++;
            } else {
              counts[1]++;
            }
          }
        }
      }
    }
    if (counts[1] > 0) {
      // Quiet when all went well (mvn -q); the ones left only cost start-up time.
      System.err.printf("class file upgrade: %d class files rewritten as Java 8, %d left as they were (%s)%n",
          counts[0], counts[1], jar.getFileName());
    }
  }

  /** The class file as a Java 8 one, or null when it is recent enough or its code cannot be given frames. */
  public static byte[] upgrade(byte[] classFile) {
    ClassReader reader = new ClassReader(classFile);
    if (reader.readUnsignedShort(6) >= FIRST_WITH_FRAMES) {
      return null;
    }
    ClassWriter writer = new ClassWriter(ClassWriter.COMPUTE_FRAMES);
    try {
      reader.accept(new ClassVisitor(Opcodes.ASM9, writer) {
        @Override
        public void visit(int version, int access, String name, String signature, String superName,
            String[] interfaces) {
          super.visit(Opcodes.V1_8, access, name, signature, superName, interfaces);
        }
      }, ClassReader.SKIP_FRAMES);
    } catch (RuntimeException e) {
      // jsr/ret, or a type the frames' common super classes cannot be found for: the old file stays.
      return null;
    }
    return writer.toByteArray();
  }
}
