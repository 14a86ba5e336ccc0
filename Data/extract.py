#!/usr/bin/python3
"""Extracts the project's real volumes from their Debian packages into .vti files.

    /usr/bin/python3 Data/extract.py OUTPUT_DIRECTORY

ct.vti:  InVesalius' Cranium example (invesalius-examples): matrix.dat from the gzipped tar
         Cranium.inv3, int16, 108 x 256 x 256 voxels (z, y, x), spacing 0.957 x 0.957 x 1.5 mm.
mri.vti: the ch2 template of MRIcron (mricron-data), NIfTI-1, uint8, 181 x 217 x 181.

Each volume's voxels are checked against a SHA-256 recorded here, so a changed or damaged source
is an error, never a silently different test image. Existing outputs whose checksum matches are
kept. Exit status 0 on success, 1 with a message naming the problem otherwise.
"""
import gzip
import hashlib
import os
import struct
import sys
import tarfile

import numpy

CT_SOURCE = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3"
MRI_SOURCE = "/usr/share/mricron/templates/ch2.nii.gz"
CT_SHA256 = "d87fd5e6aaf2c4fdf4f3fe28ee3335192fc2464ed8e9682fc78530cb837938da"
MRI_SHA256 = "38e1383cfd10824abc62dd61c9597f83ff899c82e2a84eb37737bdc83bfc9d7d"


class ExtractionError(Exception):
    pass


def say(message):
    print("[slic data] " + message, flush=True)


def require(path, package):
    if not os.path.isfile(path):
        raise ExtractionError(f"{path} is missing: install the Debian package {package} (./slic setup)")


def check(name, voxels, expected):
    digest = hashlib.sha256(numpy.ascontiguousarray(voxels).tobytes()).hexdigest()
    if digest != expected:
        raise ExtractionError(f"{name}: voxel checksum {digest} differs from the expected {expected}")
    return digest


def read_ct():
    require(CT_SOURCE, "invesalius-examples")
    try:
        with tarfile.open(CT_SOURCE, "r:gz") as archive:
            member = next((m for m in archive.getmembers() if m.name.endswith("/matrix.dat")), None)
            if member is None:
                raise ExtractionError(f"{CT_SOURCE} holds no matrix.dat")
            raw = archive.extractfile(member).read()
    except (tarfile.TarError, OSError, EOFError) as error:
        raise ExtractionError(f"{CT_SOURCE} is not a readable gzipped tar: {error}")
    shape = (108, 256, 256)
    if len(raw) != 2 * shape[0] * shape[1] * shape[2]:
        raise ExtractionError(f"{CT_SOURCE}: matrix.dat has {len(raw)} bytes, not int16 {shape}")
    voxels = numpy.frombuffer(raw, dtype="<i2").reshape(shape)
    return voxels, (0.957, 0.957, 1.5)


def read_mri():
    require(MRI_SOURCE, "mricron-data")
    try:
        with gzip.open(MRI_SOURCE, "rb") as stream:
            raw = stream.read()
    except (OSError, EOFError) as error:
        raise ExtractionError(f"{MRI_SOURCE} is not a readable gzip file: {error}")
    if len(raw) < 352 or struct.unpack("<i", raw[0:4])[0] != 348 or raw[344:347] != b"n+1":
        raise ExtractionError(f"{MRI_SOURCE} is not a little-endian single-file NIfTI-1 image")
    dims = struct.unpack("<8h", raw[40:56])
    datatype, bitpix = struct.unpack("<2h", raw[70:74])
    pixdim = struct.unpack("<8f", raw[76:108])
    offset = int(struct.unpack("<f", raw[108:112])[0])
    nx, ny, nz = dims[1], dims[2], dims[3]
    if dims[0] != 3 or datatype != 2 or bitpix != 8:
        raise ExtractionError(f"{MRI_SOURCE}: expected a 3-D uint8 volume, got dims {dims}, datatype {datatype}")
    count = nx * ny * nz
    if len(raw) < offset + count:
        raise ExtractionError(f"{MRI_SOURCE} is truncated: {len(raw) - offset} voxel bytes of {count}")
    voxels = numpy.frombuffer(raw, dtype=numpy.uint8, count=count, offset=offset).reshape((nz, ny, nx))
    return voxels, (float(pixdim[1]), float(pixdim[2]), float(pixdim[3]))


def write_vti(path, voxels, spacing):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

    nz, ny, nx = voxels.shape
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*spacing)
    scalars = numpy_to_vtk(numpy.ascontiguousarray(voxels).ravel(), deep=True)
    scalars.SetName("density")
    image.GetPointData().SetScalars(scalars)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path + ".part")
    writer.SetInputData(image)
    writer.SetCompressorTypeToZLib()
    # Inline binary: this VTK (ParaView 5.11 on Debian 12, system expat) cannot read back the
    # appended data it writes.
    writer.SetDataModeToBinary()
    if writer.Write() != 1:
        raise ExtractionError(f"cannot write {path}")
    os.replace(path + ".part", path)


def read_back(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader

    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    if scalars is None:
        raise ExtractionError(f"{path} does not read back")
    return vtk_to_numpy(scalars)


def stamp_matches(path, digest):
    try:
        with open(path + ".sha256") as stamp:
            return os.path.isfile(path) and stamp.read().strip() == digest
    except OSError:
        return False


def extract(name, reader, expected, directory):
    path = os.path.join(directory, name + ".vti")
    if stamp_matches(path, expected):
        say(f"{name}: {path} is up to date")
        return
    say(f"{name}: reading and checking the source")
    voxels, spacing = reader()
    digest = check(name, voxels, expected)
    say(f"{name}: writing {path} ({voxels.shape[2]}x{voxels.shape[1]}x{voxels.shape[0]}, spacing {spacing})")
    write_vti(path, voxels, spacing)
    check(name + " as written to " + path, read_back(path), expected)
    with open(path + ".sha256", "w") as stamp:
        stamp.write(digest + "\n")


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    directory = argv[1]
    os.makedirs(directory, exist_ok=True)
    try:
        extract("ct", read_ct, CT_SHA256, directory)
        extract("mri", read_mri, MRI_SHA256, directory)
    except ExtractionError as error:
        print(f"[slic data] error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
