"""yt frontend for rsph snapshots.

    import yt, rsph_yt
    ds = yt.load("out/test1/rsph/snapshot_0001.h5")
    ds.all_data()["PartType0", "Density"]

Importing this module registers RsphDataset with yt (yt 4 registers every Dataset subclass).
It claims the files whose /Header has Code = "rsph" and takes the domain from BoxLowerCorner and
BoxSize, the periodicity from Periodic and the units from /Units (SWIFT's attribute names, cgs).
Every /PartType0 dataset is a field under its own name; GADGET's singular aliases (Density,
SmoothingLength, InternalEnergy) feed yt's SPH fields, e.g. ("gas", "density").

ds.dimensionality is the run's Dimension; on the unused axes of a 1D or 2D run (where the particles
sit at 0) the domain is centred on 0, as wide as the box's largest side. yt 4.1 cannot index
one-dimensional particle data with ds.r[...]: use ds.all_data() or ds.ortho_ray(0, (0, 0)).
smoothing_length is rsph's h as written: rsph's Gaussian kernel reaches 3h, yt's SPH kernels (for
projections and slices) reach smoothing_length, so yt's smoothed images are the sharper.
"""
import numpy as np
from yt.frontends.gadget.data_structures import GadgetHDF5Dataset
from yt.frontends.gadget.fields import GadgetFieldInfo
from yt.utilities.on_demand_imports import _h5py as h5py

__all__ = ["RsphDataset", "RsphFieldInfo", "is_rsph_snapshot"]

CODE = "rsph"


def is_rsph_snapshot(path):
    """True if path is an HDF5 file whose /Header carries Code = "rsph"."""
    try:
        with h5py.File(path, mode="r") as f:
            code = f["Header"].attrs["Code"]
    except Exception:  # not HDF5, no /Header, no Code: not ours
        return False
    if isinstance(code, bytes):
        code = code.decode("utf-8", "replace")
    return str(code) == CODE


class RsphFieldInfo(GadgetFieldInfo):
    # rsph's plural names (the singular GADGET ones are links to the same data).
    known_particle_fields = GadgetFieldInfo.known_particle_fields + (
        ("Densities", ("code_mass / code_length**3", [], None)),
        ("Pressures", ("code_pressure", ["pressure"], None)),
        ("InternalEnergies", ("code_specific_energy", [], None)),
        ("SmoothingLengths", ("code_length", [], None)),
        ("Origin", ("", [], None)),
    )


class RsphDataset(GadgetHDF5Dataset):
    """An rsph snapshot: GADGET-HDF5 layout with a 3-component BoxSize and SWIFT's /Units.

    A subclass of yt's GadgetHDF5Dataset, whose _is_valid accepts any HDF5 file with a /Header:
    yt.load keeps only the most derived of the frontends that accept a file, so this one wins
    for rsph snapshots without an ambiguity, and GADGET files stay GADGET's.
    """

    _field_info_class = RsphFieldInfo

    def __init__(self, filename, dataset_type="gadget_hdf5", index_order=None,
                 index_filename=None, kernel_name=None, unit_system="cgs",
                 default_species_fields=None):
        super().__init__(filename, dataset_type, index_order=index_order,
                         index_filename=index_filename, kernel_name=kernel_name,
                         unit_system=unit_system, default_species_fields=default_species_fields)
        # GADGET's constructor re-expresses the code units in kpc and Msun, which rounds them:
        # set them again as the file states them.
        self._set_code_unit_attributes()

    @classmethod
    def _is_valid(cls, filename, *args, **kwargs):
        return is_rsph_snapshot(filename)

    def _parse_parameter_file(self):
        hvals = self._get_hvals()
        self.parameters = hvals
        self.parameters["HydroMethod"] = "sph"
        self.dimensionality = int(hvals["Dimension"])
        self.refine_by = 2
        self.domain_dimensions = np.ones(3, "int32")

        dim = self.dimensionality
        size = np.asarray(hvals["BoxSize"], dtype="float64").reshape(3)
        lower = np.asarray(hvals["BoxLowerCorner"], dtype="float64").reshape(3)
        left, right = lower.copy(), lower + size
        # Unused axes have size 0 and particles at 0; yt needs a width on every axis.
        half = 0.5 * max(float(size[:dim].max()), 1.0e-300)
        left[dim:], right[dim:] = -half, half
        self.domain_left_edge, self.domain_right_edge = left, right
        periodic = np.asarray(hvals["Periodic"]).reshape(3)
        self._periodicity = tuple(bool(p) for p in periodic)

        self.cosmological_simulation = 0
        self.current_redshift = 0.0
        self.omega_lambda = 0.0
        self.omega_matter = 0.0
        self.hubble_constant = 1.0  # GADGET's unit conversions multiply by h
        self.current_time = float(hvals["Time"])
        self.file_count = 1
        self.filename_template = self.parameter_filename

    def _set_code_unit_attributes(self):
        u = self._get_uvals()
        self.length_unit = self.quan(float(u["Unit length in cgs (U_L)"]), "cm")
        self.mass_unit = self.quan(float(u["Unit mass in cgs (U_M)"]), "g")
        self.time_unit = self.quan(float(u["Unit time in cgs (U_t)"]), "s")
        self.temperature_unit = self.quan(float(u["Unit temperature in cgs (U_T)"]), "K")
        self.velocity_unit = self.length_unit / self.time_unit
        self.specific_energy_unit = self.velocity_unit**2
        self.magnetic_unit = self.quan(1.0, "gauss")  # no magnetic fields
