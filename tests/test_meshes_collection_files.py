"""Mesh collections: which files a folder or glob names, and their stable, unique mesh names."""

import pytest

from meshes import collection_files, expand_collection_names


def _touch(root, *paths):
    for path in paths:
        (root / path).parent.mkdir(parents=True, exist_ok=True)
        (root / path).write_text("x")


def test_a_folder_names_every_file_below_it_by_its_path(tmp_path):
    _touch(tmp_path, "data/a.obj", "data/lion/pose0.obj", "data/lion/pose0.ply", "data/.hidden.obj",
           "data/.git/x.obj")
    files = collection_files("mine", "data", tmp_path)
    assert list(files) == ["mine-a.obj", "mine-lion-pose0.obj", "mine-lion-pose0.ply"]
    assert files["mine-lion-pose0.obj"] == tmp_path / "data/lion/pose0.obj"


def test_a_glob_with_braces_and_double_star_matches_at_any_depth(tmp_path):
    _touch(tmp_path, "data/a.obj", "data/deep/er/b.stl", "data/c.txt", "other/d.obj")
    files = collection_files("mine", "data/**/*.{obj,stl}", tmp_path)
    assert list(files) == ["mine-a.obj", "mine-deep-er-b.stl"]
    absolute = collection_files("mine", str(tmp_path / "data" / "*.obj"), "/nowhere")
    assert list(absolute) == ["mine-a.obj"]


def test_odd_characters_give_a_hashed_name_that_other_files_never_change(tmp_path):
    _touch(tmp_path, "data/a b.obj", "data/a_b.obj", "data/a-b.obj")
    names = list(collection_files("mine", "data", tmp_path))
    assert len(set(names)) == 3 and "mine-a_b.obj" in names
    hashed = sorted(n for n in names if n != "mine-a_b.obj")
    assert all(n.startswith("mine-a_b.obj-") and len(n) == len("mine-a_b.obj-") + 8 for n in hashed)
    (tmp_path / "data/a_b.obj").unlink()
    assert sorted(collection_files("mine", "data", tmp_path)) == hashed


def test_a_pattern_matching_nothing_names_the_key(tmp_path):
    with pytest.raises(ValueError, match=r"collections\.mine: 'none/\*\.obj' matches no file"):
        collection_files("mine", "none/*.obj", tmp_path)


def test_a_collection_name_in_a_mesh_list_stands_for_its_meshes():
    config = {"benchmark_meshes": ["sphere", "mine"], "distortions": {"noise": {"meshes": ["mine"]},
                                                                      "soup": {}},
              "ablation": {"meshes": ["mine", "mine-a.obj"]}, "mesh_families": {"cad": ["mine"]}}
    out = expand_collection_names(config, {"mine": ["mine-a.obj", "mine-b.obj"]})
    assert out["benchmark_meshes"] == ["sphere", "mine-a.obj", "mine-b.obj"]
    assert out["distortions"]["noise"]["meshes"] == ["mine-a.obj", "mine-b.obj"]
    assert "meshes" not in out["distortions"]["soup"]
    assert out["ablation"]["meshes"] == ["mine-a.obj", "mine-b.obj"]
    assert out["mesh_families"]["cad"] == ["mine-a.obj", "mine-b.obj"]
    assert config["benchmark_meshes"] == ["sphere", "mine"]  # the input is left as it was
