"""The mesh route: boxes to a triangle mesh (manifold3d), and Reeb graphs of meshes."""
