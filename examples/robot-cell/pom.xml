<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <!-- A project of its own, as a user's controller would be: it depends on org.pddls artifacts only. -->
  <groupId>org.pddls.examples</groupId>
  <artifactId>robot-cell</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>PDDLS example: robot cell controller</name>
  <description>A control loop over the paper's pegs-and-holes cell: re-resolve and re-plan as the scene changes.</description>

  <properties>
    <!-- The PDDLS release used; the same as the repository's project version. -->
    <pddls.version>0.1.0-SNAPSHOT</pddls.version>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
  </properties>

  <!-- The versions PDDLS is built and tested with (OWL API, Jena and what they share, e.g. Guava), so that this
       project's dependencies converge to them: pddls-parent's dependency management, imported. -->
  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.pddls</groupId>
        <artifactId>pddls-parent</artifactId>
        <version>${pddls.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-resolver</artifactId>
      <version>${pddls.version}</version>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-planner</artifactId>
      <version>${pddls.version}</version>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>runtime</scope>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-junit</artifactId>
      <version>${pddls.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <systemPropertyVariables>
            <org.slf4j.simpleLogger.defaultLogLevel>warn</org.slf4j.simpleLogger.defaultLogLevel>
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
      </plugin>
      <plugin>
        <!-- The skill library checked and its scenarios planned in every build. -->
        <groupId>org.pddls</groupId>
        <artifactId>pddls-maven-plugin</artifactId>
        <version>${pddls.version}</version>
        <executions><execution><goals><goal>check</goal><goal>plan</goal></goals></execution></executions>
        <configuration>
          <scenarios>
            <scenario>
              <domains><domain>src/main/pddls/domain.pddls</domain></domains>
              <problem>src/test/pddls/first-scene.pddls</problem>
              <knowledge><file>src/main/knowledge/commonsense.ttl</file><file>src/test/knowledge/first-scene.ttl</file></knowledge>
              <expect>solvable</expect>
              <maxSteps>1</maxSteps>
            </scenario>
            <scenario>
              <domains><domain>src/main/pddls/domain.pddls</domain></domains>
              <problem>src/test/pddls/pillar-without-hole.pddls</problem>
              <knowledge><file>src/main/knowledge/commonsense.ttl</file><file>src/test/knowledge/pillar-without-hole.ttl</file></knowledge>
              <expect>unsolvable</expect>
            </scenario>
          </scenarios>
        </configuration>
      </plugin>
      <plugin>
        <!-- mvn -q exec:java: the demonstration (Main). -->
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.5.0</version>
        <configuration>
          <mainClass>org.pddls.examples.robotcell.Main</mainClass>
          <arguments><argument>${project.basedir}</argument></arguments>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
