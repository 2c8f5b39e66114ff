<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.pddls</groupId>
    <artifactId>pddls-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <!-- For users' builds: PDDLS sources checked, scenarios planned, resolutions written, in the Maven lifecycle. -->
  <artifactId>pddls-maven-plugin</artifactId>
  <packaging>maven-plugin</packaging>
  <name>PDDLS Maven plugin</name>
  <description>Goals check, plan and resolve: a skill library that no longer parses, resolves or plans fails the build.</description>

  <prerequisites>
    <maven>3.8</maven>
  </prerequisites>

  <dependencies>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-jena</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-reasoning</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-resolver</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-planner</artifactId>
    </dependency>
    <dependency>
      <!-- Maven's own logging binding serves the libraries' SLF4J calls inside the build. -->
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.apache.maven</groupId>
      <artifactId>maven-plugin-api</artifactId>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.apache.maven.plugin-tools</groupId>
      <artifactId>maven-plugin-annotations</artifactId>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter-api</artifactId>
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
        <artifactId>maven-plugin-plugin</artifactId>
        <configuration>
          <goalPrefix>pddls</goalPrefix>
        </configuration>
      </plugin>
      <plugin>
        <!-- Three small real projects under src/it (passing, broken domain, unsolvable scenario) built with
             this plugin. Their local repository is target/it-repo: invoker:install puts the plugin and its
             dependencies there, so nothing is installed into the user's repository; src/it/settings.xml
             makes the user's repository their only (file) remote for anything else. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-invoker-plugin</artifactId>
        <configuration>
          <cloneProjectsTo>${project.build.directory}/it</cloneProjectsTo>
          <localRepositoryPath>${project.build.directory}/it-repo</localRepositoryPath>
          <settingsFile>src/it/settings.xml</settingsFile>
          <postBuildHookScript>verify</postBuildHookScript>
          <goals><goal>verify</goal></goals>
          <streamLogs>false</streamLogs>
          <skipInvocation>${pddls.skipIts}</skipInvocation>
          <parallelThreads>1</parallelThreads>
        </configuration>
        <executions>
          <execution>
            <id>integration-test</id>
            <goals>
              <goal>install</goal>
              <goal>run</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
